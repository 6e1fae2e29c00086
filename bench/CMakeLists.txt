add_executable(brink_bench brink_bench.cpp density_yardstick.cpp)
target_include_directories(brink_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(brink_bench PRIVATE BRINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(brink_bench PRIVATE -Wall -Wextra)
target_link_libraries(brink_bench PRIVATE brink fmt::fmt)

add_executable(exact_bench exact_bench.cpp)
target_compile_options(exact_bench PRIVATE -Wall -Wextra)
target_link_libraries(exact_bench PRIVATE brink fmt::fmt)

add_executable(io_throughput io_throughput.cpp)
target_compile_options(io_throughput PRIVATE -Wall -Wextra)
target_link_libraries(io_throughput PRIVATE brink fmt::fmt)

add_executable(hull_bench hull_bench.cpp)
target_include_directories(hull_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(hull_bench PRIVATE -Wall -Wextra)
target_link_libraries(hull_bench PRIVATE brink fmt::fmt)

# The 2D curves: figures for docs/surfaces_2d.md (curve_report) and the stage timings (curve_bench).
add_executable(curve_report curve_report.cpp)
target_include_directories(curve_report PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(curve_report PRIVATE -Wall -Wextra)
target_link_libraries(curve_report PRIVATE brink fmt::fmt)

# The mesh distances are the surface tests' own (tests/support), so both measure the same way.
add_executable(surface_bench surface_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/mesh_distance.cpp)
target_include_directories(surface_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_options(surface_bench PRIVATE -Wall -Wextra)
target_link_libraries(surface_bench PRIVATE brink CGAL::CGAL fmt::fmt)

add_executable(curve_bench curve_bench.cpp)
target_compile_definitions(curve_bench PRIVATE BRINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(curve_bench PRIVATE -Wall -Wextra)
target_link_libraries(curve_bench PRIVATE brink fmt::fmt)

# Peak memory and time of each stage of the CLI's detect path (read, detect, write): docs/performance.md.
add_executable(memory_stages memory_stages.cpp)
target_compile_options(memory_stages PRIVATE -Wall -Wextra)
target_link_libraries(memory_stages PRIVATE brink fmt::fmt)

# VTK XML against legacy VTK, and expat against pugixml on the same XML (pugixml only here).
find_library(PUGIXML_LIBRARY pugixml)
if(PUGIXML_LIBRARY)
  add_executable(vtk_xml_throughput vtk_xml_throughput.cpp)
  target_include_directories(vtk_xml_throughput PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(vtk_xml_throughput PRIVATE -Wall -Wextra)
  target_link_libraries(vtk_xml_throughput PRIVATE brink fmt::fmt ${PUGIXML_LIBRARY})
endif()

# Ghost traffic and load per rank under MPI (docs/scaling.md); run it with mpirun.
if(BRINK_WITH_MPI)
  add_executable(mpi_share_bench mpi_share_bench.cpp)
  target_compile_options(mpi_share_bench PRIVATE -Wall -Wextra)
  target_link_libraries(mpi_share_bench PRIVATE brink_mpi fmt::fmt)
  add_executable(mpi_read_bench mpi_read_bench.cpp)
  target_link_libraries(mpi_read_bench PRIVATE brink_mpi fmt::fmt)
endif()

# What vertex normals, attribute interpolation and smoothing add to a reconstruction (docs/surfaces.md).
add_executable(vertex_data_bench vertex_data_bench.cpp)
target_compile_options(vertex_data_bench PRIVATE -Wall -Wextra)
target_link_libraries(vertex_data_bench PRIVATE brink fmt::fmt)

# The sliver removal alone on marching tetrahedra's mesh of a frame, per thread count.
add_executable(sliver_bench sliver_bench.cpp)
target_include_directories(sliver_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(sliver_bench PRIVATE -Wall -Wextra)
target_link_libraries(sliver_bench PRIVATE brink fmt::fmt)

# What checking a frame's positions once saves (issue 25 #5): one check's and one lower corner's pass.
add_executable(check_once_bench check_once_bench.cpp)
target_include_directories(check_once_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(check_once_bench PRIVATE BRINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(check_once_bench PRIVATE -Wall -Wextra)
target_link_libraries(check_once_bench PRIVATE brink fmt::fmt)
