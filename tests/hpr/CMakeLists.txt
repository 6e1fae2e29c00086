brink_add_test(hpr_tests LINKS brink_hpr SOURCES flip_test.cpp viewpoints_test.cpp visibility_test.cpp detect_test.cpp)
