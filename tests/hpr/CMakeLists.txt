brink_add_test(hpr_tests flip_test.cpp viewpoints_test.cpp visibility_test.cpp detect_test.cpp)
