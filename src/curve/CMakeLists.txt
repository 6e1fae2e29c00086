# 2D free-surface curves from the boundary particles and their normals (the paper's Sec. 5, Figs. 9-10).
target_sources(brink PRIVATE
  apss_field.cpp
  band_grid.cpp
  curve_writers.cpp
  disc_union.cpp
  empty_loops.cpp
  imls_field.cpp
  marching_squares.cpp
  oriented_points.cpp
  rbf_field.cpp
  reconstruct_curves.cpp
  spacing.cpp
  symmetric_difference.cpp)
# Eigen is header-only: needed to build brink, not by its users.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(brink PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
