add_executable(atomspace_bench atomspace_bench.cc)
target_link_libraries(atomspace_bench PRIVATE atomplan_core)

find_package(benchmark REQUIRED)
add_executable(search_bench search_bench.cc)
target_link_libraries(search_bench PRIVATE atomplan_core benchmark::benchmark)

add_executable(language_bench language_bench.cc)
target_link_libraries(language_bench PRIVATE atomplan_language benchmark::benchmark)

if(ATOMPLAN_WITH_PERSIST)
  add_executable(persist_bench persist_bench.cc)
  target_link_libraries(persist_bench PRIVATE atomplan_persist)
  target_compile_definitions(persist_bench PRIVATE ATOMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
