# The brink library. Each stage folder adds its own sources with target_sources.
add_library(brink)
add_library(brink::brink ALIAS brink)
target_compile_features(brink PUBLIC cxx_std_20)
target_include_directories(brink PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(brink PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(brink PUBLIC OpenMP::OpenMP_CXX PRIVATE CGAL::CGAL fmt::fmt)
set_target_properties(brink PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Which optional parts were built (brink/features.hpp): the options reach this one file, so no other
# source compiles differently with them.
target_sources(brink PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/features.cpp)
set(brink_feature_definitions "")
foreach(part HDF5 NPZ OPEN3D MPI)
  list(APPEND brink_feature_definitions "BRINK_WITH_${part}=$<BOOL:${BRINK_WITH_${part}}>")
endforeach()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/features.cpp PROPERTIES
  COMPILE_DEFINITIONS "${brink_feature_definitions}")

add_subdirectory(validation)
add_subdirectory(spatial)
add_subdirectory(hull)
add_subdirectory(implicit)
add_subdirectory(curve)
add_subdirectory(hpr)
add_subdirectory(io)
add_subdirectory(exact)
add_subdirectory(sph)
add_subdirectory(methods)
add_subdirectory(registry)
add_subdirectory(sampling)
add_subdirectory(surface)
add_subdirectory(reconstruct)
