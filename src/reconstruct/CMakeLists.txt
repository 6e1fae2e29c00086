# brink/reconstruct.hpp: the Sec. 5 chain as one call, and its table of named options.
target_sources(brink PRIVATE reconstruct.cpp parameters.cpp)
