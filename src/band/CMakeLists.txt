# What the 2D curves and the 3D surfaces share, templated on the dimension: the band's frame and its
# block grid.
brink_folder_library(band USES spatial validation)
target_sources(brink_band_objects PRIVATE band_frame.cpp block_grid.cpp)
