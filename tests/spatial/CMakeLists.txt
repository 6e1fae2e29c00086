brink_add_test(spatial_tests LINKS brink_spatial SOURCES grid_test.cpp binned_block_test.cpp)
