# The method registry: one entry file per method, the table that lists them, and compare().
brink_folder_library(registry USES hpr exact methods spatial validation)
target_sources(brink_registry_objects PRIVATE parameters.cpp registry.cpp compare.cpp
                             hpr_entry.cpp exact_entry.cpp muller_entry.cpp he_entry.cpp
                             orthmann_entry.cpp marrone_entry.cpp share.cpp)
