#One validator for every method's input and options, so every message has the same wording.
target_sources(brink PRIVATE checks.cpp option_ranges.cpp interrupt.cpp)
