# The HPR detector (Algorithm 1): options, viewpoints, visibility, and the pipeline that joins them.
brink_folder_library(hpr USES hull spatial validation)
target_sources(brink_hpr_objects PRIVATE cavity_cover.cpp viewpoints.cpp visibility.cpp detector.cpp)
