# The I/O layer: the readers and writers of particles, meshes and curves, one folder per format under
# formats/ (text and CSV, PLY, legacy VTK, VTK XML with .pvtu and .pvd, BGEO, PySPH HDF5, .npz, raw
# float32; meshes also as OBJ and STL, curves as SVG), on the format-agnostic pieces of core/; here the dispatch that picks a format's reader or
# writer (format_dispatch.cpp for particles, mesh_writers.cpp, curve_writers.cpp) and the declarations
# the formats and the dispatch share (formats.hpp, partial_read.hpp).
add_subdirectory(core)
brink_folder_library(io USES io_core validation features)
target_sources(brink_io_objects PRIVATE
  format_dispatch.cpp
  mesh_writers.cpp
  curve_writers.cpp
  formats/bgeo/bgeo_reader.cpp
  formats/bgeo/bgeo_writer.cpp
  formats/npz/npy_format.cpp
  formats/obj/obj_mesh_writer.cpp
  formats/npz/pickle_reader.cpp
  formats/ply/ply_header.cpp
  formats/ply/ply_mesh_writer.cpp
  formats/ply/ply_reader.cpp
  formats/ply/ply_range_reader.cpp
  formats/ply/ply_writer.cpp
  formats/raw3f/raw3f_reader.cpp
  formats/stl/stl_mesh_writer.cpp
  formats/svg/svg_curve_writer.cpp
  formats/text/csv_writer.cpp
  formats/text/text_reader.cpp
  formats/text/text_writer.cpp
  formats/vtk/vtk_curve_writer.cpp
  formats/vtk/vtk_cursor.cpp
  formats/vtk/vtk_reader.cpp
  formats/vtk/vtk_mesh_writer.cpp
  formats/vtk/vtk_types.cpp
  formats/vtk/vtk_writer.cpp
  formats/vtk_xml/collection.cpp
  formats/vtk_xml/mesh_vtp_writer.cpp
  formats/vtk_xml/pvtu.cpp
  formats/vtk_xml/vtk_xml_head.cpp
  formats/vtk_xml/vtk_xml_payload.cpp
  formats/vtk_xml/vtk_xml_range_reader.cpp
  formats/vtk_xml/vtk_xml_reader.cpp
  formats/vtk_xml/vtk_xml_writer.cpp
  formats/vtk_xml/vtp_curve_writer.cpp)

# PySPH HDF5 (BRINK_WITH_HDF5, found at the top): the reader and its checks of the file's metadata;
# without it hdf5_off.cpp says so. libhdf5's headers and definitions reach the reader alone.
if(BRINK_WITH_HDF5)
  target_sources(brink_io_objects PRIVATE formats/hdf5/hdf5_reader.cpp formats/hdf5/hdf5_superblock.cpp)
  # -isystem: libhdf5's headers are not held to brink's warnings.
  list(TRANSFORM HDF5_C_INCLUDE_DIRS PREPEND "-isystem" OUTPUT_VARIABLE brink_hdf5_includes)
  set_source_files_properties(formats/hdf5/hdf5_reader.cpp TARGET_DIRECTORY brink_io_objects PROPERTIES
    COMPILE_OPTIONS "${brink_hdf5_includes}"
    COMPILE_DEFINITIONS "$<TARGET_PROPERTY:HDF5::HDF5,INTERFACE_COMPILE_DEFINITIONS>")
  # Linked by path: it reaches users only inside libbrink.so, which the export names alone.
  target_link_libraries(brink_io_objects PRIVATE ${HDF5_C_LIBRARIES})
else()
  target_sources(brink_io_objects PRIVATE formats/hdf5/hdf5_off.cpp)
endif()

# .npz (BRINK_WITH_NPZ): zip archives by libzip (libzip-dev, found by path at the top, linked into
# libbrink.so like HDF5); without it npz_off.cpp says so.
if(BRINK_WITH_NPZ)
  target_sources(brink_io_objects PRIVATE formats/npz/npz_reader.cpp)
  if(NOT BRINK_LIBZIP_INCLUDE_DIR IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)  # Debian's is /usr/include
    set_source_files_properties(formats/npz/npz_reader.cpp TARGET_DIRECTORY brink_io_objects PROPERTIES
      COMPILE_OPTIONS "-isystem${BRINK_LIBZIP_INCLUDE_DIR}")
  endif()
  target_link_libraries(brink_io_objects PRIVATE ${BRINK_LIBZIP_LIBRARY})
else()
  target_sources(brink_io_objects PRIVATE formats/npz/npz_off.cpp)
endif()
# VTK XML: zlib (de)compresses vtkZLibDataCompressor blocks.
target_link_libraries(brink_io_objects PRIVATE ZLIB::ZLIB)
