# SPH pieces shared by the kernel detectors (methods/) and the surfaces (surface/): kernels, the
# particles in the sparse grid with their neighbour loop, number densities, small symmetric matrices.
target_sources(brink PRIVATE particles.cpp density.cpp)
