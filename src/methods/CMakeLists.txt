# The paper's four comparison detectors (Müller, He, Orthmann, Marrone); their SPH pieces are in sph/
target_sources(brink PRIVATE number_density.cpp
                             muller.cpp he.cpp orthmann.cpp marrone.cpp)
