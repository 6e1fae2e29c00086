brink_add_test(sph_tests LINKS brink_sph SOURCES sph_kernels_test.cpp small_matrix_test.cpp)
