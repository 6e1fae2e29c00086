# Spatial structures shared by every detector: the sparse grid, neighbour cells, bins, point copies.
brink_folder_library(spatial)
target_sources(brink_spatial_objects PRIVATE grid.cpp grid_frame.cpp neighbour_cells.cpp point_copy.cpp)
