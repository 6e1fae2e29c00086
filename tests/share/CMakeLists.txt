brink_add_test(share_tests LINKS brink_registry SOURCES share_test.cpp)
brink_add_test(partial_read_tests LINKS brink_io SOURCES partial_read_test.cpp)
# PySPH HDF5 hyperslabs, with the HDF5 part (the test writes its own PySPH-layout files).
if(BRINK_WITH_HDF5)
  target_sources(partial_read_tests PRIVATE partial_read_hdf5_test.cpp)
  target_link_libraries(partial_read_tests PRIVATE HDF5::HDF5)
endif()
