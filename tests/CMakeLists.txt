find_package(GTest REQUIRED)
include(GoogleTest)

set(ATOMPLAN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the project")

add_executable(atomplan_tests
  atomspace_test.cc
  atomese_test.cc
  matcher_test.cc
  corpus_test.cc
  planner_test.cc
  planner_api_test.cc
  search_space_test.cc
  pddl_test.cc
  heuristics_test.cc
  landmarks_test.cc
  export_test.cc
  differential_test.cc
  costs_test.cc
  registry_test.cc
  adl_test.cc
  plan_neighbourhood_test.cc
  pruning_test.cc
  symmetry_test.cc
  causal_links_test.cc
)
target_link_libraries(atomplan_tests PRIVATE atomplan_core GTest::gtest_main)


if(ATOMPLAN_WITH_PERSIST)
add_executable(atomplan_persist_tests persist_test.cc)
pkg_check_modules(SQLITE3_TESTS REQUIRED IMPORTED_TARGET sqlite3)
target_link_libraries(atomplan_persist_tests PRIVATE atomplan_persist PkgConfig::SQLITE3_TESTS GTest::gtest_main)
target_compile_definitions(atomplan_persist_tests PRIVATE ATOMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(atomplan_persist_tests DISCOVERY_TIMEOUT 60)
endif()

if(ATOMPLAN_WITH_LANGUAGE)
add_executable(atomplan_language_tests language_test.cc english_table_test.cc)
target_link_libraries(atomplan_language_tests PRIVATE atomplan_language GTest::gtest_main)
gtest_discover_tests(atomplan_language_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(atomplan_language_tests PRIVATE ATOMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(ATOMPLAN_WITH_PERCEPTION)
add_executable(atomplan_robot_tests robot_test.cc)
target_link_libraries(atomplan_robot_tests PRIVATE atomplan_robot GTest::gtest_main)
target_compile_definitions(atomplan_robot_tests PRIVATE ATOMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(atomplan_robot_tests DISCOVERY_TIMEOUT 60)
endif()
target_compile_definitions(atomplan_tests PRIVATE
  ATOMPLAN_SHARED_DIR="${ATOMPLAN_SHARED_DIR}"
  ATOMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(atomplan_tests DISCOVERY_TIMEOUT 60)

# The include graph: each module includes only the ones below it.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layers_point_one_way COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.py ${PROJECT_SOURCE_DIR})

add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:atomplan> ${PROJECT_SOURCE_DIR} ${ATOMPLAN_SHARED_DIR})

if(ATOMPLAN_WITH_PERSIST)
  # SQLite files and a real PostgreSQL server (tests/postgres.sh), started and stopped by the test.
  add_test(NAME kb_end_to_end COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kb_test.sh $<TARGET_FILE:atomplan> ${PROJECT_SOURCE_DIR})
  set_tests_properties(kb_end_to_end PROPERTIES TIMEOUT 300)
endif()

if(ATOMPLAN_ROS_BUILT)
  # A real roscore on loopback, atomplan_node, and a rospy client (tests/ros_client.py).
  add_test(NAME ros_nodes_against_roscore COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros_test.sh ${CMAKE_BINARY_DIR}
           ${PROJECT_SOURCE_DIR})
  set_tests_properties(ros_nodes_against_roscore PROPERTIES TIMEOUT 300)
endif()

if(ATOMPLAN_WITH_PERCEPTION)
  # The real server on loopback: its API from a real HTTP client (and 50 concurrent ones), its page in
  # headless Chromium; screenshots in build/test-artefacts/.
  add_test(NAME serve_api_and_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_test.sh $<TARGET_FILE:atomplan>
           ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-artefacts)
  set_tests_properties(serve_api_and_browser PROPERTIES TIMEOUT 600)
endif()

add_test(NAME paper_search_on_the_paper_task
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paper_search_full.sh $<TARGET_FILE:atomplan> ${PROJECT_SOURCE_DIR})
set_tests_properties(paper_search_on_the_paper_task PROPERTIES LABELS slow TIMEOUT 900)
add_test(NAME regressions_right_or_refused
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regressions_test.sh $<TARGET_FILE:atomplan> ${PROJECT_SOURCE_DIR} ${ATOMPLAN_SHARED_DIR})
# The consumer is built with this build's compiler (and sanitizers, which an
# instrumented library needs in the program too).
set(ATOMPLAN_CONSUMER_FLAGS "")
if(ATOMPLAN_SANITIZE)
  set(ATOMPLAN_CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME install_and_consume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CXX_COMPILER} "${ATOMPLAN_CONSUMER_FLAGS}")
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

add_test(NAME man_page_renders COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_test.sh $<TARGET_FILE:atomplan> ${PROJECT_SOURCE_DIR})
set_tests_properties(man_page_renders PROPERTIES SKIP_RETURN_CODE 77)

# The scripts say 77 when they could not run a part of themselves (a build
# without a component, a clone without ../shared): ctest reports them skipped.
set_tests_properties(cli_end_to_end regressions_right_or_refused PROPERTIES SKIP_RETURN_CODE 77)
if(ATOMPLAN_WITH_PERSIST)
  set_tests_properties(kb_end_to_end PROPERTIES SKIP_RETURN_CODE 77)
endif()
if(ATOMPLAN_WITH_PERCEPTION)
  set_tests_properties(serve_api_and_browser PROPERTIES SKIP_RETURN_CODE 77)
endif()
