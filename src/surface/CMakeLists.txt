# Surfaces from the boundary particles (the paper's Sec. 5): normals, the Screened Poisson mesh and
# its cleanup, the colour-field baseline, the mesh check and the mesh writers.
target_sources(brink PRIVATE normals.cpp)
target_sources(brink PRIVATE reconstruct.cpp poisson_open3d.cpp component_support.cpp edges.cpp mesh_repair.cpp
                             mesh_topology.cpp mesh_writers.cpp colorfield.cpp
                             block_field.cpp marching_tetrahedra.cpp)

# Open3D (found at the top, so that its imported targets are seen wherever brink is linked): only
# poisson_open3d.cpp includes it.
target_link_libraries(brink PRIVATE Open3D::Open3D)
