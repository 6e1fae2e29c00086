# The I/O layer: text, PLY, legacy and XML VTK, BGEO, PySPH HDF5 and .npz, raw float32 particle files;
# .pvd collections.
target_sources(brink PRIVATE
  ascii_numbers.cpp
  atomic_file.cpp
  attribute_store.cpp
  base64.cpp
  child_process.cpp
  bgeo_reader.cpp
  bgeo_writer.cpp
  collection.cpp
  file_bytes.cpp
  file_range.cpp
  float_records.cpp
  format_dispatch.cpp
  gzip.cpp
  hdf5_reader.cpp
  hdf5_superblock.cpp
  huge_pages.cpp
  npy_format.cpp
  npz_reader.cpp
  particle_pipe.cpp
  pickle_reader.cpp
  ply_header.cpp
  ply_reader.cpp
  ply_range_reader.cpp
  pvtu.cpp
  ply_writer.cpp
  raw3f_reader.cpp
  text_columns.cpp
  text_reader.cpp
  text_writer.cpp
  vtk_cursor.cpp
  vtk_reader.cpp
  vtk_types.cpp
  vtk_writer.cpp
  vtk_xml_head.cpp
  vtk_xml_payload.cpp
  vtk_xml_range_reader.cpp
  vtk_xml_reader.cpp
  vtk_xml_writer.cpp
  write_plan.cpp
  xml_events.cpp)

# FindHDF5 probes its C wrapper with a C compile.
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)
# Global, so that the tests that write HDF5 files themselves can link the imported target too.
set_target_properties(HDF5::HDF5 PROPERTIES IMPORTED_GLOBAL TRUE)
target_include_directories(brink SYSTEM PRIVATE $<TARGET_PROPERTY:HDF5::HDF5,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(brink PRIVATE $<TARGET_PROPERTY:HDF5::HDF5,INTERFACE_COMPILE_DEFINITIONS>)

# brink is static, so whatever links it links HDF5 too, and the export must say how. Debian ships no
# HDF5 CMake package, and FindHDF5 fails in a C++-only project, so brinkConfig.cmake cannot look HDF5
# up again; brink::hdf5 carries the library files found here, by path, into both exports instead.
add_library(brink_hdf5 INTERFACE)
set_target_properties(brink_hdf5 PROPERTIES EXPORT_NAME hdf5)
target_link_libraries(brink_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
target_link_libraries(brink PRIVATE brink_hdf5)

# zlib (found at the top, for .bgeo.gz) is found again by brinkConfig.cmake for the static library's
# users. Zip archives for .npz (libzip-dev): Debian's libzip CMake package fails to load without the
# separate zip tools (its targets name /usr/bin/zipcmp), so the library is found by path and carried
# into the exports as brink::zip, the way brink::hdf5 is.
find_library(BRINK_LIBZIP_LIBRARY NAMES zip REQUIRED)
find_path(BRINK_LIBZIP_INCLUDE_DIR zip.h REQUIRED)
target_include_directories(brink SYSTEM PRIVATE ${BRINK_LIBZIP_INCLUDE_DIR})
add_library(brink_zip INTERFACE)
set_target_properties(brink_zip PROPERTIES EXPORT_NAME zip)
target_link_libraries(brink_zip INTERFACE ${BRINK_LIBZIP_LIBRARY})
target_link_libraries(brink PRIVATE ZLIB::ZLIB brink_zip)
# VTK XML: expat parses the XML head, zlib (de)compresses vtkZLibDataCompressor blocks.
find_package(EXPAT REQUIRED)
target_link_libraries(brink PRIVATE EXPAT::EXPAT)
