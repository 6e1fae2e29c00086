brink_add_test(io_tests
  atomic_write_test.cpp
  attribute_values_test.cpp
  bgeo_test.cpp
  cross_format_test.cpp
  format_dispatch_test.cpp
  child_process_test.cpp
  hdf5_outside_data_test.cpp
  hdf5_reader_test.cpp
  npz_reader_test.cpp
  ply_reader_test.cpp
  ply_writer_test.cpp
  special_target_test.cpp
  text_columns_test.cpp
  text_reader_test.cpp
  temporaries_test.cpp
  text_writer_test.cpp
  vtk_reader_test.cpp
  vtk_reference_files_test.cpp
  vtk_writer_test.cpp
  vtk_xml_test.cpp)
# The HDF5 test writes its own PySPH-layout files.
target_link_libraries(io_tests PRIVATE HDF5::HDF5)
# The BGEO test deflates gzip members of its own.
target_link_libraries(io_tests PRIVATE ZLIB::ZLIB)
