find_package(GTest REQUIRED)
find_package(Qhull REQUIRED)
include(GoogleTest)

# brink_add_test(NAME [LINKS library... SOURCES] source...): one GoogleTest executable, its cases registered
# with CTest. LINKS names the folder libraries of src/ it tests (brink_io ..., cmake/folder_library.cmake;
# brink, the whole library, when empty), so building one test program compiles only those folders.
function(brink_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINKS;SOURCES")
  if(NOT arg_LINKS)
    set(arg_LINKS brink)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINKS} GTest::gtest_main CGAL::CGAL Qhull::qhull_r fmt::fmt)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  # Tests set options by designated initializers ({.rho = 2}): GCC 12's -Wextra warns of every member
  # left to its default there, which is the point of the syntax (GCC bug 96868).
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "BRINK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(spatial)
add_subdirectory(band)
add_subdirectory(hull)
add_subdirectory(curve)
add_subdirectory(hpr)
add_subdirectory(io)
add_subdirectory(exact)
add_subdirectory(sph)
add_subdirectory(methods)
add_subdirectory(registry)
add_subdirectory(sampling)
add_subdirectory(share)
# The MPI tests write PySPH HDF5 frames of their own among the others, so they need the HDF5 part too.
if(BRINK_WITH_MPI AND BRINK_BUILD_CLI AND BRINK_WITH_HDF5)
  add_subdirectory(mpi)
elseif(BRINK_WITH_MPI AND BRINK_BUILD_CLI)
  message(STATUS "brink: the MPI tests (tests/mpi) need BRINK_WITH_HDF5 and are not built")
endif()
add_subdirectory(surface)
add_subdirectory(reconstruct)
add_subdirectory(cli)
add_subdirectory(package)
add_subdirectory(catalogue)

# The dataset generators' own tests (Python; cases needing gmsh, PySPH or npm skip when those are absent).
add_test(NAME datasets_pytest COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider datasets/tests
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The fresh-machine check: every Debian package that this build's compiles and links and the tests'
# Python imports use is installed by scripts/install-deps.sh (a package installed by hand fails it).
add_test(NAME install_list COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_install_list.py ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Every repository path that docs/*.md and README.md name exists (a move cannot leave a doc behind).
add_test(NAME doc_paths COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_doc_paths.py ${PROJECT_SOURCE_DIR})
# The layers of src/ (no include upward) and where each public header is implemented.
add_test(NAME include_layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
# Every subcommand's outputs on the bundled data byte for byte as recorded (tests/golden/outputs.sha256;
# --update records a meant change, which review then sees in that file's diff).
add_test(NAME golden_outputs COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/golden/golden_outputs.py $<TARGET_FILE:brink_cli>)
# The routes of docs/architecture.md done once (tests/examples/*.patch): each still applies and touches
# the files its route lists.
add_test(NAME route_examples COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_route_examples.py ${PROJECT_SOURCE_DIR})
# Every tracked C++ file as clang-format 14 writes it (make format rewrites them).
add_test(NAME clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh ${PROJECT_SOURCE_DIR})
# Format knowledge in one table: no source outside src/io/core/format_table.cpp names a file extension.
add_test(NAME format_literals COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_format_literals.py ${PROJECT_SOURCE_DIR})
