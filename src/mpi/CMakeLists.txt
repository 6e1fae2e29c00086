# brink over MPI (BRINK_WITH_MPI): collective error agreement, the bisection of a frame's cells, the ghost
# exchange around the library's share API, the frame counter of frame farms, the .pvtu piece commit and
# one frame's band surface shared by the ranks. Above reconstruct/ (the chain its shared frame runs),
# registry/ (the share API) and io/ (the ranks' partial reads); brink_mpi is what the CLI and the MPI
# tests link.
brink_folder_library(mpi USES registry io reconstruct COMPILES_WITH fmt::fmt)
target_sources(brink_mpi_objects PRIVATE collective.cpp decomposition.cpp distributed.cpp distributed_read.cpp
               distributed_surface.cpp distributed_reconstruct.cpp frame_farm.cpp piece_commit.cpp
               frame_counter.cpp particle_records.cpp two_dimensional.cpp)
target_link_libraries(brink_mpi_objects PUBLIC MPI::MPI_CXX)
