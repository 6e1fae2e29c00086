# 2D free-surface curves from the boundary particles and their normals (the paper's Sec. 5, Figs. 9-10).
brink_folder_library(curve USES band implicit spatial validation)
target_sources(brink_curve_objects PRIVATE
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
set_source_files_properties(symmetric_difference.cpp TARGET_DIRECTORY brink_curve_objects PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
