# 2D free-surface curves from the boundary particles and their normals (the paper's Sec. 5, Figs. 9-10).
target_sources(brink PRIVATE
  band_grid.cpp
  disc_union.cpp
  empty_loops.cpp
  marching_squares.cpp
  oriented_points.cpp
  rbf_field.cpp
  reconstruct_curves.cpp
  spacing.cpp
  symmetric_difference.cpp)
# CGAL's arrangement iterators cast a list node to the face type that holds it (a static_cast UBSan's
# vptr check reports under make sanitize); the cast is CGAL's own design, not brink's to change.
set_source_files_properties(symmetric_difference.cpp TARGET_DIRECTORY brink PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
# Eigen (header-only) is needed to build brink, not by its users: its include folder only, so that
# neither export of brink (installed or build tree) names the Eigen3::Eigen target.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
get_target_property(brink_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(brink SYSTEM PRIVATE ${brink_eigen_include})
