# The pytest suite of the Python module, as one CTest test. It compares the module with the CLI and
# with the C++ library called directly (reference_flags), so both are built first.
add_executable(brink_python_reference reference_flags.cpp)
target_link_libraries(brink_python_reference PRIVATE brink)
target_compile_options(brink_python_reference PRIVATE -Wall -Wextra)

set(brink_cli_path "")
if(TARGET brink_cli)
  set(brink_cli_path $<TARGET_FILE:brink_cli>)
endif()
add_test(NAME python_pytest
         COMMAND ${CMAKE_COMMAND} -E env
                 PYTHONPATH=${CMAKE_BINARY_DIR}/python
                 BRINK_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 BRINK_CLI=${brink_cli_path}
                 BRINK_REFERENCE=$<TARGET_FILE:brink_python_reference>
                 BRINK_BUILD_DIR=${CMAKE_BINARY_DIR}
                 BRINK_PYTHON_INSTALL_DIR=${BRINK_PYTHON_INSTALL_DIR}
                 OMP_WAIT_POLICY=PASSIVE
                 ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The Blender add-on in a headless Blender (blender/tests/run_checks.sh), where one is installed
# (scripts/install-deps.sh installs Debian's).
find_program(BRINK_BLENDER blender)
if(BRINK_BLENDER)
  add_test(NAME blender_addon
           COMMAND ${PROJECT_SOURCE_DIR}/blender/tests/run_checks.sh ${CMAKE_BINARY_DIR} ${BRINK_BLENDER})
  set_tests_properties(blender_addon PROPERTIES ENVIRONMENT "BRINK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "blender not found: ctest blender_addon left out (scripts/install-deps.sh installs it)")
endif()
