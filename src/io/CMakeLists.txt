# The I/O layer: text, PLY, legacy and XML VTK, BGEO, PySPH HDF5 and .npz, raw float32 particle files;
# .pvd collections; the mesh and curve writers.
brink_folder_library(io USES validation features)
target_sources(brink_io_objects PRIVATE
  ascii_numbers.cpp
  atomic_file.cpp
  attribute_store.cpp
  base64.cpp
  child_process.cpp
  bgeo_reader.cpp
  bgeo_writer.cpp
  collection.cpp
  index_names.cpp
  curve_writers.cpp
  file_bytes.cpp
  file_range.cpp
  float_records.cpp
  format_dispatch.cpp
  compressed_input.cpp
  csv_writer.cpp
  format_table.cpp
  frame_sequence.cpp
  mesh_arrays.cpp
  mesh_vtp_writer.cpp
  mesh_writers.cpp
  gzip.cpp
  huge_pages.cpp
  npy_format.cpp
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

# PySPH HDF5 (BRINK_WITH_HDF5, found at the top): the reader and its checks of the file's metadata;
# without it hdf5_off.cpp says so. libhdf5's headers and definitions reach the reader alone.
if(BRINK_WITH_HDF5)
  target_sources(brink_io_objects PRIVATE hdf5_reader.cpp hdf5_superblock.cpp)
  # -isystem: libhdf5's headers are not held to brink's warnings.
  list(TRANSFORM HDF5_C_INCLUDE_DIRS PREPEND "-isystem" OUTPUT_VARIABLE brink_hdf5_includes)
  set_source_files_properties(hdf5_reader.cpp TARGET_DIRECTORY brink_io_objects PROPERTIES
    COMPILE_OPTIONS "${brink_hdf5_includes}"
    COMPILE_DEFINITIONS "$<TARGET_PROPERTY:HDF5::HDF5,INTERFACE_COMPILE_DEFINITIONS>")
  # Linked by path: it reaches users only inside libbrink.so, which the export names alone.
  target_link_libraries(brink_io_objects PRIVATE ${HDF5_C_LIBRARIES})
else()
  target_sources(brink_io_objects PRIVATE hdf5_off.cpp)
endif()

# zlib (found at the top) for .bgeo.gz.
target_link_libraries(brink_io_objects PRIVATE ZLIB::ZLIB)
# .npz (BRINK_WITH_NPZ): zip archives by libzip (libzip-dev, found by path at the top, linked into
# libbrink.so like HDF5); without it npz_off.cpp says so.
if(BRINK_WITH_NPZ)
  target_sources(brink_io_objects PRIVATE npz_reader.cpp)
  if(NOT BRINK_LIBZIP_INCLUDE_DIR IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)  # Debian's is /usr/include
    set_source_files_properties(npz_reader.cpp TARGET_DIRECTORY brink_io_objects PROPERTIES
      COMPILE_OPTIONS "-isystem${BRINK_LIBZIP_INCLUDE_DIR}")
  endif()
  target_link_libraries(brink_io_objects PRIVATE ${BRINK_LIBZIP_LIBRARY})
else()
  target_sources(brink_io_objects PRIVATE npz_off.cpp)
endif()
# VTK XML: expat parses the XML head, zlib (de)compresses vtkZLibDataCompressor blocks.
find_package(EXPAT REQUIRED)
target_link_libraries(brink_io_objects PRIVATE EXPAT::EXPAT)
