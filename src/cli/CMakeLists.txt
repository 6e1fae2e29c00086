find_package(CLI11 REQUIRED)
add_executable(brink_cli main.cpp detect_command.cpp paths.cpp batch.cpp json_summary.cpp standard_streams.cpp shell_completion.cpp frame_patterns.cpp suggestions.cpp progress.cpp viewpoint_output.cpp common_options.cpp labels.cpp eval_command.cpp compare_command.cpp
               reconstruct_command.cpp normal_columns.cpp frame_outputs.cpp pvtu_output.cpp
               mesh_quality_summary.cpp
               reconstruct_options.cpp flag_terms.cpp frame_times.cpp read_files.cpp runtime_settings.cpp)
set_target_properties(brink_cli PROPERTIES OUTPUT_NAME brink)
target_include_directories(brink_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(brink_cli PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(brink_cli PRIVATE brink CLI11::CLI11 fmt::fmt)
# Under mpirun: the MPI session, one frame over the ranks, frame farms; one rank without BRINK_WITH_MPI.
if(BRINK_WITH_MPI)
  target_sources(brink_cli PRIVATE mpi_session.cpp mpi_detect.cpp mpi_reconstruct.cpp)
  target_link_libraries(brink_cli PRIVATE brink_mpi)
else()
  target_sources(brink_cli PRIVATE mpi_off.cpp)
endif()
install(TARGETS brink_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Shell completion (bash, zsh) and the man page, written by the brink just built from its own options
# (brink --generate, cli/shell_completion.hpp), so they cannot drift; installed by `cmake --install`.
# The man page needs help2man (scripts/install-deps.sh installs it); without it the build says so and
# goes on.
set(brink_share ${PROJECT_BINARY_DIR}/share)
set(brink_writer ${PROJECT_SOURCE_DIR}/cmake/write_command_output.cmake)
set(brink_bash_completion ${brink_share}/bash-completion/completions/brink)
set(brink_zsh_completion ${brink_share}/zsh/site-functions/_brink)
set(brink_man_sections ${brink_share}/man/brink-commands.h2m)
# Written after each link of brink_cli (not by a target of their own), so that any build that makes the
# CLI, a subset of targets too (make minimal), has them for `cmake --install`.
add_custom_command(
  TARGET brink_cli POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${brink_share}/bash-completion/completions
          ${brink_share}/zsh/site-functions ${brink_share}/man
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:brink_cli> "-DARGUMENTS=--generate bash"
          -DOUTPUT=${brink_bash_completion} -P ${brink_writer}
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:brink_cli> "-DARGUMENTS=--generate zsh"
          -DOUTPUT=${brink_zsh_completion} -P ${brink_writer}
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:brink_cli> "-DARGUMENTS=--generate man-sections"
          -DOUTPUT=${brink_man_sections} -P ${brink_writer}
  COMMENT "Writing brink's shell completion from its options"
  VERBATIM)
find_program(BRINK_HELP2MAN help2man)
if(BRINK_HELP2MAN)
  set(brink_man_page ${brink_share}/man/man1/brink.1)
  add_custom_command(
    TARGET brink_cli POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E make_directory ${brink_share}/man/man1
    COMMAND ${BRINK_HELP2MAN} --no-info --version-string=${PROJECT_VERSION}
            --name=${PROJECT_DESCRIPTION} --include=${brink_man_sections} --output=${brink_man_page}
            $<TARGET_FILE:brink_cli>
    COMMENT "Writing brink's man page (help2man)"
    VERBATIM)
  install(FILES ${brink_man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (install help2man for it)")
endif()
install(FILES ${brink_bash_completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${brink_zsh_completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
