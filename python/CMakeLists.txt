# The Python module `brink`: the pybind11 extension _brink and the package around it, laid out in the
# build tree as <build>/python/brink/, so that PYTHONPATH=<build>/python imports it without installing.
# No link-time optimisation: the bindings are thin and the library is already compiled, so it would
# only lengthen the link (pybind11 turns it on unless this is set).
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_brink MODULE
  src/array_views.cpp
  src/bench_bindings.cpp
  src/curve_bindings.cpp
  src/reconstruct_bindings.cpp
  src/detect_bindings.cpp
  src/errors.cpp
  src/feature_bindings.cpp
  src/guards.cpp
  src/io_bindings.cpp
  src/method_bindings.cpp
  src/method_options.cpp
  src/module.cpp
  src/result.cpp
  src/score_bindings.cpp
  src/share_bindings.cpp
  src/surface_bindings.cpp)
target_link_libraries(_brink PRIVATE brink)
target_compile_definitions(_brink PRIVATE BRINK_VERSION="${PROJECT_VERSION}")
target_compile_options(_brink PRIVATE -Wall -Wextra)
# The static library's symbols stay inside the module, so they cannot clash with another extension's
# copies of the same libraries in one process.
target_link_options(_brink PRIVATE -Wl,--exclude-libs,ALL)

set(BRINK_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/brink)
set_target_properties(_brink PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BRINK_PYTHON_PACKAGE_DIR})
set(brink_python_files __init__.py __init__.pyi _guards.py blender_support.py paraview_support.py py.typed)
foreach(file IN LISTS brink_python_files)
  configure_file(brink/${file} ${BRINK_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# cmake --install puts the package where this interpreter looks under the install prefix:
# lib/pythonX.Y/dist-packages on Debian (/usr/local/lib/python3.11/dist-packages for /usr/local),
# site-packages elsewhere (a virtual environment, for one).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
get_filename_component(python_site_name "${python_platlib}" NAME)
set(BRINK_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${python_site_name}"
    CACHE STRING "Where cmake --install puts the Python package brink, relative to the install prefix")
install(TARGETS _brink LIBRARY DESTINATION ${BRINK_PYTHON_INSTALL_DIR}/brink COMPONENT python)
list(TRANSFORM brink_python_files PREPEND brink/)
install(FILES ${brink_python_files} DESTINATION ${BRINK_PYTHON_INSTALL_DIR}/brink COMPONENT python)
# The Poisson plug-in beside the installed module too, where the library looks first (dladdr), so an
# installed module finds it whatever the prefix.
if(TARGET brink_open3d)
  install(TARGETS brink_open3d LIBRARY DESTINATION ${BRINK_PYTHON_INSTALL_DIR}/brink COMPONENT python)
endif()

# The ParaView plugin (one Python file, docs/paraview.md): beside the package in the build tree
# (<build>/paraview, which finds <build>/python), in share/brink/paraview when installed.
configure_file(${PROJECT_SOURCE_DIR}/paraview/brink_paraview.py ${CMAKE_BINARY_DIR}/paraview/brink_paraview.py
               COPYONLY)
install(FILES ${PROJECT_SOURCE_DIR}/paraview/brink_paraview.py DESTINATION share/brink/paraview
        COMPONENT python)

# The Blender add-on (a package, docs/blender.md): beside the module in the build tree
# (<build>/blender/brink_blender, which finds <build>/python), in share/brink/blender when installed.
file(GLOB brink_blender_files RELATIVE ${PROJECT_SOURCE_DIR}/blender/brink_blender
     ${PROJECT_SOURCE_DIR}/blender/brink_blender/*.py)
foreach(file IN LISTS brink_blender_files)
  configure_file(${PROJECT_SOURCE_DIR}/blender/brink_blender/${file}
                 ${CMAKE_BINARY_DIR}/blender/brink_blender/${file} COPYONLY)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/blender/brink_blender DESTINATION share/brink/blender COMPONENT python
        FILES_MATCHING PATTERN "*.py")

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
