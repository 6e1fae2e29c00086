brink_add_test(registry_tests LINKS brink_registry SOURCES registry_test.cpp parameters_test.cpp compare_test.cpp)
