# Implicit functions from oriented points (APSS, IMLS), one template for the 2D curves and the 3D
# surfaces.
brink_folder_library(implicit USES spatial)
target_sources(brink_implicit_objects PRIVATE point_set_field.cpp)
