add_executable(atomspace_bench atomspace_bench.cc)
target_link_libraries(atomspace_bench PRIVATE atomplan_core)

find_package(benchmark REQUIRED)
add_executable(search_bench search_bench.cc)
target_link_libraries(search_bench PRIVATE atomplan_core benchmark::benchmark)

add_executable(language_bench language_bench.cc)
target_link_libraries(language_bench PRIVATE atomplan_language benchmark::benchmark)
