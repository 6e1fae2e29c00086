# SPH pieces shared by the kernel detectors (methods/) and the surfaces (surface/): kernels, the
# particles in the sparse grid with their neighbour loop, number densities, small symmetric matrices.
brink_folder_library(sph USES spatial validation)
target_sources(brink_sph_objects PRIVATE particles.cpp density.cpp)
