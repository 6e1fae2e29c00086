# libFuzzer harnesses (issue 15), a project of their own so that the normal build never needs clang:
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build build-fuzz
# (`make fuzz` does this and runs each harness for FUZZ_SECONDS). The library is built here again with
# the fuzzer's coverage instrumentation and ASan + UBSan, every report fatal.
cmake_minimum_required(VERSION 3.25)
project(brink_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(sanitizers "-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -fsanitize=fuzzer-no-link ${sanitizers}")
set(BUILD_TESTING OFF CACHE BOOL "" FORCE)
set(BRINK_BUILD_CLI OFF CACHE BOOL "" FORCE)
set(BRINK_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
add_subdirectory(.. brink EXCLUDE_FROM_ALL)

function(brink_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE brink::brink)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../src)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${name} PRIVATE ${ARGN})
endfunction()

foreach(format text ply vtk vtkxml hdf5 bgeo npz raw3f)
  brink_add_fuzzer(fuzz_read_${format} reader_fuzzer.cpp -DBRINK_FUZZ_FORMAT="${format}")
endforeach()
target_compile_definitions(fuzz_read_hdf5 PRIVATE BRINK_FUZZ_HDF5)
brink_add_fuzzer(fuzz_pickle pickle_fuzzer.cpp)
brink_add_fuzzer(fuzz_roundtrip roundtrip_fuzzer.cpp)
brink_add_fuzzer(fuzz_detector detector_fuzzer.cpp)
brink_add_fuzzer(fuzz_vtkxml_range vtkxml_range_fuzzer.cpp)  # the MPI ranks' point ranges
brink_add_fuzzer(fuzz_collection collection_fuzzer.cpp)  # .pvtu and .pvd indexes with their members
find_package(HDF5 COMPONENTS C QUIET)
if(HDF5_FOUND)  # external links, external storage and virtual datasets refused
  brink_add_fuzzer(fuzz_hdf5_outside hdf5_outside_fuzzer.cpp)
  target_link_libraries(fuzz_hdf5_outside PRIVATE HDF5::HDF5)
endif()
