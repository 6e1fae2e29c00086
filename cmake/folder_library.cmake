# One library per folder of src/, with the folders it may use spelled out (the layers of
# scripts/check_layers.py, docs/architecture.md):
#
#   brink_folder_library(NAME [DIRECTORY DIR] [USES NAME...] [COMPILES_WITH TARGET...])
#
# makes three targets:
#  - brink_NAME_objects, an OBJECT library: the folder adds its sources to it (target_sources). It sees
#    the internal headers of src/DIR/ (DIR defaults to NAME) and of the folders it USES, transitively,
#    and no others: its include path holds a view (build/src_views/NAME/) with one link, DIR -> src/DIR,
#    so `#include "io/..."` from a folder that does not use io does not compile.
#  - brink_NAME, an INTERFACE library for consumers (tests, benchmarks, the sanitizer stage): its own
#    objects and those of every folder it uses, so io_tests can link brink_io alone.
#  - brink_NAME_layer_check (BRINK_CHECK_LAYERS, on by default): a shared library of those same objects
#    linked with --no-undefined, so a call into a folder that is not used fails to link.
# The public brink library (src/CMakeLists.txt) is made from every folder's objects.
#
# Every folder compiles with the flags the one brink target gave all sources (brink_headers, and
# privately brink_folder_base: CGAL's -frounding-math, fmt, Eigen's headers), so splitting the library
# changes no object's code; COMPILES_WITH replaces brink_folder_base for a folder that was never part
# of that target (mpi/: fmt only).
option(BRINK_CHECK_LAYERS "Link each folder of src/ on its own (--no-undefined) to check its dependencies" ON)

function(brink_folder_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "DIRECTORY" "USES;COMPILES_WITH")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "brink_folder_library(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_DIRECTORY)
    set(arg_DIRECTORY ${name})
  endif()
  if(NOT arg_COMPILES_WITH)
    set(arg_COMPILES_WITH brink_folder_base)
  endif()
  set(objects brink_${name}_objects)
  add_library(${objects} OBJECT)
  set_target_properties(${objects} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${objects} PRIVATE -Wall -Wextra -Wpedantic)

  set(view ${PROJECT_BINARY_DIR}/src_views/${name})
  get_filename_component(link_parent ${view}/${arg_DIRECTORY} DIRECTORY)
  file(MAKE_DIRECTORY ${link_parent})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${arg_DIRECTORY} ${view}/${arg_DIRECTORY} SYMBOLIC)
  target_include_directories(${objects} PUBLIC $<BUILD_INTERFACE:${view}>)

  # The objects of this folder and of every folder below it that it uses, each once.
  set(closure ${name})
  foreach(used IN LISTS arg_USES)
    if(NOT TARGET brink_${used}_objects)
      message(FATAL_ERROR "brink_folder_library(${name}): folder library '${used}' is not defined (yet): "
                          "define the folders lowest layer first (src/CMakeLists.txt)")
    endif()
    get_property(used_closure GLOBAL PROPERTY brink_folder_closure_${used})
    list(APPEND closure ${used_closure})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set_property(GLOBAL PROPERTY brink_folder_closure_${name} ${closure})
  list(TRANSFORM arg_USES PREPEND brink_ OUTPUT_VARIABLE used_objects)
  list(TRANSFORM used_objects APPEND _objects)
  target_link_libraries(${objects} PUBLIC brink_headers ${used_objects} PRIVATE ${arg_COMPILES_WITH})

  add_library(brink_${name} INTERFACE)
  target_link_libraries(brink_${name} INTERFACE ${objects})
  foreach(folder IN LISTS closure)
    target_link_libraries(brink_${name} INTERFACE $<TARGET_OBJECTS:brink_${folder}_objects>)
  endforeach()

  if(BRINK_CHECK_LAYERS)
    add_library(brink_${name}_layer_check SHARED ${PROJECT_SOURCE_DIR}/cmake/layer_check.cpp)
    target_link_libraries(brink_${name}_layer_check PRIVATE brink_${name})
    target_link_options(brink_${name}_layer_check PRIVATE -Wl,--no-undefined)
    set_target_properties(brink_${name}_layer_check PROPERTIES
                          LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/layer_checks)
  endif()
endfunction()
