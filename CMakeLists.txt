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

# Installation: a namespaced target that other CMake projects can find_package(brink), from the
# install prefix or, through the build-tree export, with brink_DIR set to this build folder.
install(TARGETS brink brink_hdf5 brink_zip EXPORT brinkTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/brink DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT brinkTargets NAMESPACE brink:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brink)
export(EXPORT brinkTargets NAMESPACE brink:: FILE ${PROJECT_BINARY_DIR}/brinkTargets.cmake)
# One config file serves both trees: it finds brinkTargets.cmake beside itself.
configure_package_config_file(cmake/brinkConfig.cmake.in ${PROJECT_BINARY_DIR}/brinkConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brink)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/brinkConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/brinkConfig.cmake ${PROJECT_BINARY_DIR}/brinkConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brink)
