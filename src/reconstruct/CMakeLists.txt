# brink/reconstruct.hpp: the Sec. 5 chain as one call, and its table of named options.
brink_folder_library(reconstruct USES registry surface curve features)
target_sources(brink_reconstruct_objects PRIVATE reconstruct.cpp parameters.cpp)
