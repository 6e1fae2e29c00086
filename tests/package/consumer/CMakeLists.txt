# A brink user's project. C++ only, as most are: brinkConfig.cmake must not need another language.
cmake_minimum_required(VERSION 3.25)
project(brink_consumer LANGUAGES CXX)

find_package(brink 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE brink::brink)
