# The paper's four comparison detectors (Müller, He, Orthmann, Marrone) and their shared SPH pieces.
target_sources(brink PRIVATE particles.cpp density.cpp number_density.cpp
                             muller.cpp he.cpp orthmann.cpp marrone.cpp)
