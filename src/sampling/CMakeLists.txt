# What the particles say before a run: rho from the file or the sampling, planar data, odd fractions.
brink_folder_library(sampling USES io)
target_sources(brink_sampling_objects PRIVATE rho_choice.cpp rho_estimate.cpp)
