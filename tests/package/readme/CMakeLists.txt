# Compiles the README's library snippet (extracted into SNIPPET_DIR by run_consumer.cmake) against brink.
cmake_minimum_required(VERSION 3.25)
project(brink_readme_snippet LANGUAGES CXX)

find_package(brink 0.1 REQUIRED)
add_executable(readme_snippet main.cpp)
target_include_directories(readme_snippet PRIVATE ${SNIPPET_DIR})
target_link_libraries(readme_snippet PRIVATE brink::brink)
