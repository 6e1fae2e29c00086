# One validator for every method's input and options, so every message has the same wording.
brink_folder_library(validation)
target_sources(brink_validation_objects PRIVATE checks.cpp points.cpp check_count.cpp option_ranges.cpp interrupt.cpp)
