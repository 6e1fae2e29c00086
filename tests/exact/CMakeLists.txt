# The exact rho-boundary: clippers, cross-checks against CGAL's Delaunay triangulation and against sphere
# sampling, analytic lattices, edge cases, and the accuracy metrics.
brink_add_test(exact_tests LINKS brink_exact brink_io SOURCES
  cell_polygon_test.cpp
  cell_polyhedron_test.cpp
  delaunay_reference.cpp
  delaunay_crosscheck_test.cpp
  neighbour_block_test.cpp
  sampling_test.cpp
  lattice_test.cpp
  exact_inputs_test.cpp
  underflow_test.cpp
  vortex_frame_test.cpp
  metrics_test.cpp)
