# A program that embeds atomplan from an installed copy: find_package(atomplan).
cmake_minimum_required(VERSION 3.25)
project(atomplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(atomplan 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE atomplan::atomplan_core)
