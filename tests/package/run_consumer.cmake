# Configures, builds and runs a small project that uses brink the way a user does, with find_package.
#   cmake -DMODE=install|build-tree -DBRINK_BUILD_DIR=DIR -DCONSUMER_DIR=DIR -DWORK_DIR=DIR
#         [-DPROGRAM=NAME] [-DRUN_ARGS=a;b] [-DREADME=FILE] [-DGENERATOR=G] [-DCXX_COMPILER=C]
#         [-DCXX_LAUNCHER=L] [-DCLI=bin/brink -DVERSION=X.Y.Z] -P run_consumer.cmake
# install: `cmake --install` the already-built BRINK_BUILD_DIR into WORK_DIR/prefix (brink itself is
# never rebuilt here) and find it through CMAKE_PREFIX_PATH. build-tree: brink_DIR=BRINK_BUILD_DIR.
# README: its library snippet is extracted into WORK_DIR/snippet for the project to include.
cmake_minimum_required(VERSION 3.25)
foreach(var MODE BRINK_BUILD_DIR CONSUMER_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer.cmake: -D${var}= is required")
  endif()
endforeach()
if(NOT DEFINED PROGRAM)
  set(PROGRAM consumer)
endif()

# Runs a command and stops the test with its output when it fails.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
if(MODE STREQUAL "install")
  run_step("cmake --install" ${CMAKE_COMMAND} --install ${BRINK_BUILD_DIR} --prefix ${prefix})
  # The exported package names no file of the build machine outside the prefix (a consumer's machine
  # has other paths, or no -dev packages at all).
  file(GLOB exported ${prefix}/lib/cmake/brink/*.cmake)
  foreach(file IN LISTS exported)
    file(STRINGS ${file} absolute REGEX "[\";]/(usr|opt|home|root|work|tmp)/")
    if(absolute)
      message(FATAL_ERROR "${file} names paths of the build machine:\n${absolute}")
    endif()
  endforeach()
  # brink's private dependencies must not be needed by its users: their lookups fail here, as on a
  # machine without libcgal-dev, libfmt-dev, libexpat1-dev, zlib1g-dev or libhdf5-dev.
  set(locate -DCMAKE_PREFIX_PATH=${prefix})
  foreach(private CGAL fmt EXPAT ZLIB HDF5 OpenMP Eigen3 Open3D MPI)
    list(APPEND locate -DCMAKE_DISABLE_FIND_PACKAGE_${private}=ON)
  endforeach()
  set(expected_dir ${prefix})
elseif(MODE STREQUAL "build-tree")
  set(locate -Dbrink_DIR=${BRINK_BUILD_DIR})
  set(expected_dir ${BRINK_BUILD_DIR})
else()
  message(FATAL_ERROR "run_consumer.cmake: MODE must be install or build-tree, not '${MODE}'")
endif()

if(DEFINED README)
  include(${CMAKE_CURRENT_LIST_DIR}/extract_snippet.cmake)
  brink_extract_snippet(${README} ${WORK_DIR}/snippet)
  list(APPEND locate -DSNIPPET_DIR=${WORK_DIR}/snippet)
endif()

set(options -DCMAKE_BUILD_TYPE=Release)
if(GENERATOR)
  list(APPEND options -G ${GENERATOR})
endif()
if(CXX_COMPILER)
  list(APPEND options -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(CXX_LAUNCHER)
  list(APPEND options -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
run_step("configuring ${CONSUMER_DIR}" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build ${options} ${locate})

# find_package must have taken this brink, not another copy on the system.
file(STRINGS ${WORK_DIR}/build/CMakeCache.txt found_dir REGEX "^brink_DIR:")
string(REGEX REPLACE "^brink_DIR:[A-Z]+=" "" found_dir "${found_dir}")
cmake_path(IS_PREFIX expected_dir "${found_dir}" NORMALIZE inside)
if(NOT inside)
  message(FATAL_ERROR "find_package(brink) found '${found_dir}', not the copy under ${expected_dir}")
endif()

run_step("building ${CONSUMER_DIR}" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_step("running ${PROGRAM}" ${WORK_DIR}/build/${PROGRAM} ${RUN_ARGS})
message(STATUS "${PROGRAM}: ${step_output}")

# The command-line tool is installed too, at CLI under the prefix, and runs from there.
if(MODE STREQUAL "install" AND DEFINED CLI)
  if(NOT EXISTS ${prefix}/${CLI})
    message(FATAL_ERROR "cmake --install put no ${CLI} under ${prefix}")
  endif()
  run_step("${CLI} --version" ${prefix}/${CLI} --version)
  string(FIND "${step_output}" "${VERSION}" at)
  if(at LESS 0)
    message(FATAL_ERROR "${CLI} --version printed '${step_output}', not the package version ${VERSION}")
  endif()
endif()
