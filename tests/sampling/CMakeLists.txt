brink_add_test(sampling_tests LINKS brink_sampling SOURCES sampling_test.cpp)
