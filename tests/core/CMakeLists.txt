brink_add_test(core_tests flip_test.cpp grid_test.cpp viewpoints_test.cpp binned_block_test.cpp hull_corners_test.cpp visibility_test.cpp detect_test.cpp)
