# The brink library: one object library per folder (cmake/folder_library.cmake), defined lowest layer
# first, each naming the folders it uses; the static library brink is made from all of their objects.

# What every folder and its users see: the public headers, C++20, OpenMP.
add_library(brink_headers INTERFACE)
target_compile_features(brink_headers INTERFACE cxx_std_20)
target_include_directories(brink_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(brink_headers INTERFACE OpenMP::OpenMP_CXX)
# What every folder compiles with, privately, as the single brink target did: CGAL's and fmt's usage
# requirements (CGAL's -frounding-math for every source, so no object's floating point changes with
# the split) and Eigen's headers (header-only, needed to build brink, not by its users: its include
# folder only, so that no export of brink names the Eigen3::Eigen target).
add_library(brink_folder_base INTERFACE)
get_target_property(brink_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(brink_folder_base SYSTEM INTERFACE ${brink_eigen_include})
target_link_libraries(brink_folder_base INTERFACE CGAL::CGAL fmt::fmt)

# Which optional parts were built (brink/features.hpp) and what a left-out one says (src/not_built.hpp,
# the layer "." below every folder): the options reach this one file, so no other source compiles
# differently with them.
brink_folder_library(features DIRECTORY not_built.hpp)
target_sources(brink_features_objects PRIVATE features.cpp)
set(brink_feature_definitions "")
foreach(part HDF5 NPZ OPEN3D MPI)
  list(APPEND brink_feature_definitions "BRINK_WITH_${part}=$<BOOL:${BRINK_WITH_${part}}>")
endforeach()
set_source_files_properties(features.cpp TARGET_DIRECTORY brink_features_objects PROPERTIES
  COMPILE_DEFINITIONS "${brink_feature_definitions}")

add_subdirectory(validation)
add_subdirectory(spatial)
add_subdirectory(hull)
add_subdirectory(implicit)
add_subdirectory(band)
add_subdirectory(sph)
add_subdirectory(hpr)
add_subdirectory(exact)
add_subdirectory(methods)
add_subdirectory(curve)
add_subdirectory(io)
add_subdirectory(registry)
add_subdirectory(sampling)
add_subdirectory(surface)
add_subdirectory(reconstruct)

# The library the CLI, the Python module and the tests of the upper layers link, and libbrink.so is
# made from (the top CMakeLists.txt): every folder's objects in one archive. Linked privately, the
# object libraries add their objects and their own dependencies (zlib, expat, libhdf5 ...), not their
# include views.
set(brink_library_folders features validation spatial hull implicit band sph io_core hpr exact methods curve io registry
                          sampling surface reconstruct)
add_library(brink STATIC)
add_library(brink::brink ALIAS brink)
target_link_libraries(brink PUBLIC brink_headers)
foreach(folder IN LISTS brink_library_folders)
  target_link_libraries(brink PRIVATE brink_${folder}_objects)
endforeach()
set_target_properties(brink PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE CXX)
