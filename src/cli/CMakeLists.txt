find_package(CLI11 REQUIRED)
add_executable(brink_cli main.cpp detect_command.cpp paths.cpp batch.cpp json_summary.cpp standard_streams.cpp frame_patterns.cpp suggestions.cpp progress.cpp viewpoint_output.cpp common_options.cpp labels.cpp eval_command.cpp compare_command.cpp
               reconstruct_command.cpp normal_columns.cpp frame_outputs.cpp pvtu_output.cpp
               mesh_quality_summary.cpp
               reconstruct_curves_2d.cpp frame_times.cpp read_files.cpp)
set_target_properties(brink_cli PROPERTIES OUTPUT_NAME brink)
target_include_directories(brink_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(brink_cli PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(brink_cli PRIVATE brink CLI11::CLI11 fmt::fmt)
# Under mpirun: the MPI session, one frame over the ranks, frame farms; one rank without BRINK_WITH_MPI.
if(BRINK_WITH_MPI)
  target_sources(brink_cli PRIVATE mpi_session.cpp mpi_detect.cpp)
  target_link_libraries(brink_cli PRIVATE brink_mpi)
else()
  target_sources(brink_cli PRIVATE mpi_off.cpp)
endif()
install(TARGETS brink_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
