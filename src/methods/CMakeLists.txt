# The paper's four comparison detectors (Müller, He, Orthmann, Marrone); their SPH pieces are in sph/
brink_folder_library(methods USES sph validation)
target_sources(brink_methods_objects PRIVATE number_density.cpp
                             muller.cpp he.cpp orthmann.cpp marrone.cpp)
