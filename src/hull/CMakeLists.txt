# Convex-hull corners of small point sets: CGAL in 2D, brink's incremental hull in 3D.
target_sources(brink PRIVATE hull_corners_cgal.cpp hull_corners_3d.cpp)
