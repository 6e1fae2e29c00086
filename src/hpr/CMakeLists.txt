# The HPR detector (Algorithm 1): options, viewpoints, visibility, and the pipeline that joins them.
target_sources(brink PRIVATE viewpoints.cpp visibility.cpp detector.cpp)
