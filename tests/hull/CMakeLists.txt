brink_add_test(hull_tests LINKS brink_hull SOURCES hull_corners_test.cpp)
