brink_add_test(cli_tests detect_cli_test.cpp batch_cli_test.cpp input_checks_cli_test.cpp overwrite_cli_test.cpp eval_cli_test.cpp reconstruct_cli_test.cpp
               reconstruct_2d_cli_test.cpp
               optional_parts_cli_test.cpp environment_cli_test.cpp
               messages_cli_test.cpp format_table_cli_test.cpp pvtu_commit_cli_test.cpp
               streams_cli_test.cpp completion_cli_test.cpp
               pvd_commit_cli_test.cpp check_once_cli_test.cpp)
target_compile_definitions(cli_tests PRIVATE BRINK_BIN="$<TARGET_FILE:brink_cli>" BRINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(cli_tests brink_cli)
