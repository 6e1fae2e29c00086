brink_add_test(surface_tests LINKS brink_surface brink_registry brink_reconstruct SOURCES decimate_test.cpp normals_test.cpp band_surface_test.cpp sheet_surface_test.cpp droplet_surface_test.cpp
               droplets_test.cpp
               cluster_topology_test.cpp contour_numbering_test.cpp contour_openings_test.cpp
               mesh_topology_test.cpp mesh_quality_test.cpp component_support_test.cpp sliver_removal_test.cpp handle_sources_test.cpp component_bridge_test.cpp loop_tube_test.cpp vertex_normals_test.cpp mesh_attributes_test.cpp
               mesh_smoothing_test.cpp accuracy_test.cpp particle_insertion_test.cpp crossing_guard_test.cpp
               particle_pull_test.cpp pull_parts_test.cpp rim_refinement_test.cpp plane_normals_side_test.cpp edges_test.cpp
               surface_errors_test.cpp colorfield_test.cpp cgal_crosscheck_test.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/mesh_distance.cpp)
target_include_directories(surface_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# The interior sides' baseline build, which a processor with AVX2 would not take otherwise.
add_test(NAME surface_tests.PlaneNormalsSide.baseline COMMAND surface_tests --gtest_filter=PlaneNormalsSide.*
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(surface_tests.PlaneNormalsSide.baseline PROPERTIES ENVIRONMENT
                     "BRINK_PORTABLE_VECTORS=1;BRINK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# Screened Poisson with the Open3D part; without it, the message that says so.
if(BRINK_WITH_OPEN3D)
  target_sources(surface_tests PRIVATE reconstruct_test.cpp)
else()
  target_sources(surface_tests PRIVATE poisson_off_test.cpp)
endif()

# The written surfaces and normals read back by VTK's readers and meshio (python3-vtk9, python3-meshio).
add_test(NAME surface_read_back COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/read_back_test.py
                                        $<TARGET_FILE:brink_cli>)
