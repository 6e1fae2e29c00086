target_sources(brink PRIVATE grid.cpp neighbour_cells.cpp point_copy.cpp viewpoints.cpp visibility.cpp hull_corners_cgal.cpp convex_hull_3d.cpp options.cpp detector.cpp)
