# Coverage-guided fuzz targets (libFuzzer; build with clang and
# -DATOMPLAN_FUZZ=ON, which also turns on the sanitizers). `make fuzz` builds
# them and runs each for a bounded time from seed corpora made of the
# project's own files (fuzz/run.sh).
set(ATOMPLAN_FUZZ_TARGETS atomese_fuzz pddl_fuzz english_fuzz scene_fuzz plan_fuzz png_fuzz planner_fuzz)
foreach(t IN LISTS ATOMPLAN_FUZZ_TARGETS)
  add_executable(${t} ${t}.cc)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${t} PRIVATE ATOMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
foreach(t atomese_fuzz pddl_fuzz plan_fuzz planner_fuzz)
  target_link_libraries(${t} PRIVATE atomplan_core)
endforeach()
target_link_libraries(english_fuzz PRIVATE atomplan_language)
target_link_libraries(scene_fuzz PRIVATE atomplan_robot)
target_link_libraries(png_fuzz PRIVATE atomplan_robot)
add_custom_target(fuzz_targets DEPENDS ${ATOMPLAN_FUZZ_TARGETS})
