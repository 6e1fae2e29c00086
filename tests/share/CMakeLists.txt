brink_add_test(share_tests share_test.cpp)
brink_add_test(partial_read_tests partial_read_test.cpp)
target_link_libraries(partial_read_tests PRIVATE HDF5::HDF5)  # writes its own PySPH-layout files
