brink_add_test(io_tests LINKS brink_io SOURCES
  atomic_write_test.cpp
  attribute_values_test.cpp
  bgeo_test.cpp
  cross_format_test.cpp
  format_dispatch_test.cpp
  frame_sequence_test.cpp
  child_process_test.cpp
  ply_reader_test.cpp
  ply_writer_test.cpp
  raw3f_reader_test.cpp
  special_target_test.cpp
  text_columns_test.cpp
  text_reader_test.cpp
  temporaries_test.cpp
  text_writer_test.cpp
  vtk_reader_test.cpp
  vtk_reference_files_test.cpp
  vtk_writer_test.cpp
  vtk_xml_test.cpp
  silent_misreads_test.cpp)
# The readers of the optional parts, or with a part left out the message that says so.
if(BRINK_WITH_HDF5)
  target_sources(io_tests PRIVATE hdf5_reader_test.cpp hdf5_outside_data_test.cpp)
  target_link_libraries(io_tests PRIVATE HDF5::HDF5)  # writes its own PySPH-layout files
else()
  target_sources(io_tests PRIVATE hdf5_off_test.cpp)
endif()
if(BRINK_WITH_NPZ)
  target_sources(io_tests PRIVATE npz_reader_test.cpp)
else()
  target_sources(io_tests PRIVATE npz_off_test.cpp)
endif()
# The BGEO test deflates gzip members of its own.
target_link_libraries(io_tests PRIVATE ZLIB::ZLIB)
