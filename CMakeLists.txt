cmake_minimum_required(VERSION 3.25)
project(brink VERSION 0.1.0 DESCRIPTION "Boundary particles of particle fluids by hidden point removal" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BRINK_BUILD_CLI "Build the brink command-line tool" ON)
option(BRINK_BUILD_BENCHMARKS "Build the benchmark programs" ON)
# The Python module: on by default when Python's headers and pybind11 are there (Python first, so that
# pybind11 uses FindPython and Python_EXECUTABLE picks the interpreter).
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(Python_FOUND AND pybind11_FOUND)
  set(brink_python_default ON)
else()
  set(brink_python_default OFF)
endif()
option(BRINK_BUILD_PYTHON "Build the Python module brink (needs Python headers and pybind11)" ${brink_python_default})
if(BRINK_BUILD_PYTHON AND NOT (Python_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "BRINK_BUILD_PYTHON needs Python (Interpreter, Development.Module) and pybind11")
endif()
include(CTest)
# Before add_subdirectory: the targets' install rules and INSTALL_INTERFACE paths read CMAKE_INSTALL_*.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(OpenMP REQUIRED COMPONENTS CXX)
# MPI (Debian's OpenMPI): `mpirun -np P brink detect ...` shares one frame over the ranks or hands them
# frames (src/mpi, src/cli/mpi_*.cpp). On by default when MPI is found; without it brink is one process.
find_package(MPI COMPONENTS CXX QUIET)
option(BRINK_MPI "Build brink's MPI driver (mpirun -np P brink detect ...)" ${MPI_CXX_FOUND})
if(BRINK_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "BRINK_MPI needs an MPI C++ library (Debian: libopenmpi-dev)")
endif()
find_package(CGAL REQUIRED)
find_package(fmt REQUIRED)
# gzip for .bgeo.gz (zlib1g-dev); the tests build gzip and zip fixtures with it too.
find_package(ZLIB REQUIRED)
# Screened Poisson surfaces (src/surface): Debian's libopen3d-dev (which brings libeigen3-dev) exports
# the shared Open3D::Open3D, which needs the target Eigen3::Eigen; CGAL's FindEigen3 module makes
# none, so Eigen's own config file is read first.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Open3D REQUIRED)

add_subdirectory(src)
include(cmake/library_subset.cmake)
if(BRINK_MPI)
  add_subdirectory(src/mpi)
endif()
if(BRINK_BUILD_CLI)
  add_subdirectory(src/cli)
endif()
if(BRINK_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(BRINK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Installation: brink::brink is the shared libbrink.so, made from the static library's PIC objects
# linked whole. CGAL, fmt, HDF5, libzip, expat, zlib and OpenMP are linked into it privately and
# hidden (cmake/libbrink.map), so a consumer needs brink's headers (the standard library only) and
# this file, not those packages' -dev files, and no path of the build machine is exported. The tests,
# the CLI and the Python module keep linking the static library (the tests reach internal symbols).
add_library(brink_shared SHARED src/shared_library.cpp)
target_link_libraries(brink_shared PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,brink>")
target_include_directories(brink_shared PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(brink_shared PUBLIC cxx_std_20)
target_link_options(brink_shared PRIVATE -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/libbrink.map
                                         -Wl,--no-undefined)
set_target_properties(brink_shared PROPERTIES OUTPUT_NAME brink EXPORT_NAME brink
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
                      LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/libbrink.map
                      INSTALL_RPATH "$ORIGIN")
install(TARGETS brink_shared EXPORT brinkTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
install(DIRECTORY include/brink DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT brinkTargets NAMESPACE brink:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brink)
export(EXPORT brinkTargets NAMESPACE brink:: FILE ${PROJECT_BINARY_DIR}/brinkTargets.cmake)
# One config file serves both trees: it finds brinkTargets.cmake beside itself.
configure_package_config_file(cmake/brinkConfig.cmake.in ${PROJECT_BINARY_DIR}/brinkConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brink)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/brinkConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/brinkConfig.cmake ${PROJECT_BINARY_DIR}/brinkConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brink)
