# Convex-hull corners of small point sets: CGAL in 2D, brink's incremental hull in 3D.
brink_folder_library(hull USES spatial)
target_sources(brink_hull_objects PRIVATE hull_corners_cgal.cpp hull_corners_3d.cpp)
