# Surfaces from the boundary particles (the paper's Sec. 5): normals first.
target_sources(brink PRIVATE normals.cpp)
