# A project outside the tree that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.25)
project(transforms_consumer LANGUAGES CXX)
find_package(transforms 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE transforms::transforms)
