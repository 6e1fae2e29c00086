# src/io/core/: what every format is built from, knowing no format: files read whole or by range
# (mapped, gzip-inflated, from a child process), written atomically, byte order, ASCII numbers, base64,
# XML events, the attribute store, text column names, the write plan, frame patterns and the format
# table (brink/formats.hpp: every format's name, extensions and what it holds).
brink_folder_library(io_core DIRECTORY io/core)
target_sources(brink_io_core_objects PRIVATE
  ascii_numbers.cpp
  atomic_file.cpp
  attribute_store.cpp
  base64.cpp
  child_process.cpp
  compressed_input.cpp
  file_bytes.cpp
  file_range.cpp
  float_records.cpp
  format_table.cpp
  frame_sequence.cpp
  gzip.cpp
  huge_pages.cpp
  index_names.cpp
  mesh_arrays.cpp
  particle_pipe.cpp
  text_columns.cpp
  write_plan.cpp
  xml_events.cpp)
# zlib for gzip (.bgeo.gz, compressed inputs, vtkZLibDataCompressor blocks); expat for XML events.
find_package(EXPAT REQUIRED)
target_link_libraries(brink_io_core_objects PRIVATE ZLIB::ZLIB EXPAT::EXPAT)
