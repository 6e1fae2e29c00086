# The exact rho-boundary (Voronoi cell clipping) and the accuracy metrics.
brink_folder_library(exact USES spatial validation)
target_sources(brink_exact_objects PRIVATE cell_polygon.cpp cell_polyhedron.cpp exact_boundary.cpp metrics.cpp)
