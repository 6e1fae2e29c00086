# brink over MPI (BRINK_WITH_MPI): collective error agreement, the bisection of a frame's cells, the ghost
# exchange around the library's share API, and the frame counter of frame farms.
add_library(brink_mpi STATIC collective.cpp decomposition.cpp distributed.cpp distributed_read.cpp
            distributed_surface.cpp distributed_reconstruct.cpp frame_farm.cpp
            piece_commit.cpp
            frame_counter.cpp particle_records.cpp two_dimensional.cpp)
target_include_directories(brink_mpi PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_options(brink_mpi PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(brink_mpi PUBLIC brink MPI::MPI_CXX PRIVATE fmt::fmt)
