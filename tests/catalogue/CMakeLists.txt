# The catalogue of hostile inputs and flags, run through the CLI binary (issue 15).
brink_add_test(catalogue_tests catalogue_test.cpp child.cpp inputs.cpp)
target_compile_definitions(catalogue_tests PRIVATE BRINK_BIN="$<TARGET_FILE:brink_cli>"
                                                   BRINK_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/io/data")
target_link_libraries(catalogue_tests PRIVATE ZLIB::ZLIB)
# Its HDF5 files are written with libhdf5, which only a build with the HDF5 part has.
if(BRINK_WITH_HDF5)
  target_sources(catalogue_tests PRIVATE hdf5_inputs.cpp)
  target_link_libraries(catalogue_tests PRIVATE HDF5::HDF5)
else()
  target_sources(catalogue_tests PRIVATE hdf5_inputs_off.cpp)
endif()
add_dependencies(catalogue_tests brink_cli)
