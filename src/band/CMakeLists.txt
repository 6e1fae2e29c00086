# What the 2D curves and the 3D surfaces share, templated on the dimension: the band's block grid.
brink_folder_library(band USES spatial validation)
target_sources(brink_band_objects PRIVATE block_grid.cpp)
