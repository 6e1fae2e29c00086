# Surfaces from the boundary particles (the paper's Sec. 5): normals, the Screened Poisson mesh and
# its cleanup, the colour-field baseline and the mesh check (the mesh writers are in io/).
brink_folder_library(surface USES band implicit sph spatial validation io features)
target_sources(brink_surface_objects PRIVATE normals.cpp)
# The error bound that decimate.cpp keeps through its collapses.
target_sources(brink_surface_objects PRIVATE decimate_bound.cpp)
target_sources(brink_surface_objects PRIVATE reconstruct.cpp component_support.cpp edges.cpp mesh_repair.cpp component_bridge.cpp
                             mesh_topology.cpp colorfield.cpp implicit_surface.cpp
                             sheets.cpp sheet_field.cpp plane_normals.cpp oriented_points.cpp droplets.cpp marching_tetrahedra.cpp sliver_removal.cpp cycle_cut.cpp handle_sources.cpp crossing_guard.cpp
                             particle_insertion.cpp particle_pull.cpp pull_points.cpp crossing_triangles.cpp
                             triangle_quality.cpp self_intersections.cpp rim_refinement.cpp)
# Per-vertex data on the finished mesh: normals from the fields, particle attributes interpolated.
target_sources(brink_surface_objects PRIVATE vertex_normals.cpp mesh_attributes.cpp mesh_attribute_input.cpp
                                             mesh_smoothing.cpp decimate.cpp)

# Screened Poisson by Open3D (BRINK_WITH_OPEN3D, found at the top), in a module of its own that brink
# loads with dlopen on first use (poisson_module.h says why); without it poisson_off.cpp says so.
if(NOT BRINK_WITH_OPEN3D)
  target_sources(brink_surface_objects PRIVATE poisson_off.cpp)
  return()
endif()
target_sources(brink_surface_objects PRIVATE poisson_loader.cpp)
add_library(brink_open3d MODULE poisson_open3d.cpp)
target_include_directories(brink_open3d PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(brink_open3d PRIVATE -Wall -Wextra)
target_link_libraries(brink_open3d PRIVATE Open3D::Open3D OpenMP::OpenMP_CXX)
set_target_properties(brink_open3d PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
                                              CXX_VISIBILITY_PRESET hidden)
install(TARGETS brink_open3d LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/brink)
# Built with this folder, so that Poisson finds it wherever surface/ is linked.
add_dependencies(brink_surface_objects brink_open3d)
# Where the loader looks: for its file alone (the build folder's path would make every other object
# differ between two build folders).
set(brink_poisson_dirs BRINK_POISSON_BUILD_DIR="${CMAKE_BINARY_DIR}/lib"
                       BRINK_POISSON_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/brink")
set_source_files_properties(poisson_loader.cpp TARGET_DIRECTORY brink_surface_objects PROPERTIES
  COMPILE_DEFINITIONS "${brink_poisson_dirs}")
target_link_libraries(brink_surface_objects PRIVATE ${CMAKE_DL_LIBS})
