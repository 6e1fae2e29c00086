brink_add_test(registry_tests registry_test.cpp parameters_test.cpp compare_test.cpp)
