# Runs PROGRAM with ARGUMENTS (separated by spaces) and writes its standard output to OUTPUT; fails the build
# with the program's messages when it fails. For files the build makes with the brink it just built.
#   cmake -DPROGRAM=... -DARGUMENTS=... -DOUTPUT=... -P write_command_output.cmake
separate_arguments(arguments UNIX_COMMAND "${ARGUMENTS}")
execute_process(COMMAND ${PROGRAM} ${arguments} OUTPUT_FILE ${OUTPUT}.tmp ERROR_VARIABLE errors
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(REMOVE ${OUTPUT}.tmp)
  message(FATAL_ERROR "${PROGRAM} ${ARGUMENTS} failed (${rc}): ${errors}")
endif()
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
