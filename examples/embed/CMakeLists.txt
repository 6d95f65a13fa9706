# A program that embeds atomplan from an installed copy:
#   cmake -S examples/embed -B embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build embed
# The package's target carries the include directory and C++20.
cmake_minimum_required(VERSION 3.25)
project(atomplan_embed LANGUAGES CXX)
find_package(atomplan 0.1 REQUIRED)
add_executable(embed main.cc)
target_link_libraries(embed PRIVATE atomplan::atomplan_core)
