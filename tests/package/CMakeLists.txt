# Packaging: a user's project built against an installed brink and against the build tree, the
# README's library snippet, and the one-include header. Each compiles one small program (seconds)
# against the brink already built here; none rebuilds brink. `ctest -L package` runs them.
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set(toolchain -DBRINK_BUILD_DIR=${PROJECT_BINARY_DIR} -DGENERATOR=${CMAKE_GENERATOR}
              -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
set(bunny -DRUN_ARGS=${PROJECT_SOURCE_DIR}/data/bunny_volume_14k.ply$<SEMICOLON>0.30269443325815193)

add_test(NAME package.install_consumer
         COMMAND ${CMAKE_COMMAND} ${toolchain} -DMODE=install -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer ${bunny}
                 $<$<BOOL:${BRINK_BUILD_CLI}>:-DCLI=${CMAKE_INSTALL_BINDIR}/brink> -DVERSION=${PROJECT_VERSION}
                 -P ${runner})
add_test(NAME package.build_tree_consumer
         COMMAND ${CMAKE_COMMAND} ${toolchain} -DMODE=build-tree -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/build_tree_consumer ${bunny} -P ${runner})
add_test(NAME package.readme_snippet
         COMMAND ${CMAKE_COMMAND} ${toolchain} -DMODE=build-tree -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/readme
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/readme_snippet -DPROGRAM=readme_snippet
                 -DREADME=${PROJECT_SOURCE_DIR}/README.md -P ${runner})
add_test(NAME package.umbrella_header
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/umbrella_header.cmake)
set_tests_properties(package.install_consumer package.build_tree_consumer package.readme_snippet
                     package.umbrella_header PROPERTIES LABELS package TIMEOUT 300)
if(TARGET brink_cli)
  set(man OFF)
  if(BRINK_HELP2MAN)
    set(man ON)
  endif()
  add_test(NAME package.installed_shell_files
           COMMAND ${CMAKE_COMMAND} -DBRINK_BUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_shell_files -DCLI=$<TARGET_FILE:brink_cli>
                   -DMAN=${man} -DDATADIR=${CMAKE_INSTALL_DATADIR} -DMANDIR=${CMAKE_INSTALL_MANDIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_shell_files.cmake)
  set_tests_properties(package.installed_shell_files PROPERTIES LABELS package TIMEOUT 300)
endif()
