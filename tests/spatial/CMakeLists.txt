brink_add_test(spatial_tests grid_test.cpp binned_block_test.cpp)
