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
find_package(CGAL REQUIRED)
find_package(fmt REQUIRED)
# gzip for .bgeo.gz (zlib1g-dev); the tests build gzip and zip fixtures with it too.
find_package(ZLIB REQUIRED)
# Eigen's own config file (libeigen3-dev; src/curve's solvers), read before Open3D's: Open3D::Open3D
# needs the target Eigen3::Eigen, which CGAL's FindEigen3 module does not make.
find_package(Eigen3 REQUIRED NO_MODULE)

# The optional parts: each needs one library for one feature, and is built where that library is found
# (cmake/optional_part.cmake). A part left out is reported by brink where it is used (src/*_off.cpp
# files), and brink --version lists them.
include(cmake/optional_part.cmake)
# MPI (Debian's OpenMPI): `mpirun -np P brink detect ...` shares one frame over the ranks or hands them
# frames (src/mpi, src/cli/mpi_*.cpp); without it brink is one process. BRINK_MPI is the option's
# former name, still taken once from a command line or an old cache.
if(DEFINED BRINK_MPI)
  message(DEPRECATION "brink: BRINK_MPI is now called BRINK_WITH_MPI")
  set(BRINK_WITH_MPI ${BRINK_MPI} CACHE BOOL "Build brink's MPI driver" FORCE)
  unset(BRINK_MPI CACHE)
  unset(BRINK_MPI)
endif()
if(NOT DEFINED BRINK_WITH_MPI OR BRINK_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
brink_optional_part(BRINK_WITH_MPI "${MPI_CXX_FOUND}" libopenmpi-dev MPI
                    "the MPI driver (mpirun -np P brink ...)")
# Screened Poisson surfaces (--surface poisson): Debian's libopen3d-dev exports the shared
# Open3D::Open3D, linked only into the plug-in libbrink_open3d.so (src/surface).
if(NOT DEFINED BRINK_WITH_OPEN3D OR BRINK_WITH_OPEN3D)
  find_package(Open3D QUIET)
endif()
brink_optional_part(BRINK_WITH_OPEN3D "${Open3D_FOUND}" libopen3d-dev Open3D
                    "--surface poisson (Screened Poisson)")
# PySPH .h5 .hdf5 input (src/io/formats/hdf5/). FindHDF5 probes its C wrapper with a C compile. Found here,
# HDF5::HDF5 is seen by the tests that write HDF5 files themselves too.
if(NOT DEFINED BRINK_WITH_HDF5 OR BRINK_WITH_HDF5)
  enable_language(C)
  find_package(HDF5 COMPONENTS C QUIET)
endif()
brink_optional_part(BRINK_WITH_HDF5 "${HDF5_FOUND}" libhdf5-dev HDF5 ".hdf5 input")
# .npz input (src/io/formats/npz/npz_reader.cpp): zip archives by libzip. Debian's libzip CMake
# package fails to load without the separate zip tools (its targets name /usr/bin/zipcmp), so it is found by path.
if(NOT DEFINED BRINK_WITH_NPZ OR BRINK_WITH_NPZ)
  find_library(BRINK_LIBZIP_LIBRARY NAMES zip)
  find_path(BRINK_LIBZIP_INCLUDE_DIR zip.h)
endif()
if(BRINK_LIBZIP_LIBRARY AND BRINK_LIBZIP_INCLUDE_DIR)
  set(brink_libzip_found TRUE)
endif()
brink_optional_part(BRINK_WITH_NPZ "${brink_libzip_found}" libzip-dev libzip ".npz input")

# One object library per folder of src/, each naming the folders it uses (cmake/folder_library.cmake).
include(cmake/folder_library.cmake)
add_subdirectory(src)
if(BRINK_WITH_MPI)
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
