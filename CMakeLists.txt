cmake_minimum_required(VERSION 3.25)
project(atomplan VERSION 0.1 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ATOMPLAN_WERROR "Treat warnings as errors" OFF)
option(ATOMPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ATOMPLAN_BENCH "Build the benchmarks" ON)
option(ATOMPLAN_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies the sanitizers)" OFF)
if(ATOMPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ATOMPLAN_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(ATOMPLAN_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # Aggregates such as Error{message} rely on default member initializers.
  -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # g++ 12 reports false -Wrestrict positives on std::string concatenation (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
if(ATOMPLAN_WERROR)
  add_compile_options(-Werror)
endif()
if(ATOMPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(absl REQUIRED)
find_package(CLI11 REQUIRED)

# The core library, libatomplan.so: what a program embeds (planner/planner.h),
# and what the program and its component modules share.
add_library(atomplan_core SHARED
  src/atomspace/types.cc
  src/atomspace/atom_table.cc
  src/atomspace/atomspace.cc
  src/atomese/sexp.cc
  src/atomese/reader.cc
  src/atomese/writer.cc
  src/query/pattern.cc
  src/query/opencog_order.cc
  src/query/opencog_start.cc
  src/query/opencog_hash.cc
  src/query/alpha.cc
  src/query/matcher.cc
  src/query/executor.cc
  src/query/put.cc
  src/pddl/pddl.cc
  src/pddl/export.cc
  src/planner/task.cc
  src/planner/state_view.cc
  src/planner/successors.cc
  src/planner/grounded.cc
  src/planner/symmetry.cc
  src/planner/mutexes.cc
  src/planner/perimeter.cc
  src/planner/heuristics.cc
  src/planner/heuristics/blind.cc
  src/planner/heuristics/relaxed.cc
  src/planner/heuristics/lmcut.cc
  src/planner/search/search_algorithm.cc
  src/planner/search/state_registry.cc
  src/planner/search/state_space.cc
  src/planner/search/breadth_first.cc
  src/planner/search/paper.cc
  src/planner/search/packed_states.cc
  src/planner/search/grounded_bfs.cc
  src/planner/search/best_first.cc
  src/planner/search/hill_climbing.cc
  src/planner/search/anytime.cc
  src/planner/search/plan_neighbourhood.cc
  src/planner/search/portfolio.cc
  src/planner/search_factory.cc
  src/planner/plan_shortening.cc
  src/planner/landmarks.cc
  src/planner/goal_agenda.cc
  src/planner/validate.cc
  src/planner/planner.cc
  src/facts/fact.cc
)
target_include_directories(atomplan_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
set_target_properties(atomplan_core PROPERTIES OUTPUT_NAME atomplan VERSION ${PROJECT_VERSION} SOVERSION 0)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # Calls inside the library bind inside it (clang's default): a shared
  # library costs the planner nothing.
  target_compile_options(atomplan_core PRIVATE -fno-semantic-interposition)
endif()
# The libraries below go into the component modules.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
target_link_libraries(atomplan_core PUBLIC absl::flat_hash_map absl::flat_hash_set absl::function_ref absl::hash)

# The core: knowledge base, Atomese, matcher, PDDL, planner. It needs only a
# compiler, CMake, abseil (and the tests GoogleTest).

# Optional components, on by default.
option(ATOMPLAN_WITH_LANGUAGE "The English interface (Link Grammar): parse, shell, plan --facts/--goal" ON)
option(ATOMPLAN_WITH_PERCEPTION "Perception and acting (apriltag, cairo): perceive, render, demo; needs the language component" ON)
if(ATOMPLAN_WITH_PERCEPTION AND NOT ATOMPLAN_WITH_LANGUAGE)
  message(FATAL_ERROR "ATOMPLAN_WITH_PERCEPTION needs ATOMPLAN_WITH_LANGUAGE (the robot's loop talks to the operator)")
endif()
find_package(PkgConfig)
find_package(nlohmann_json REQUIRED)
option(ATOMPLAN_WITH_PERSIST "The persistent knowledge base (SQLite, PostgreSQL): --kb, the storage verbs, lessons" ON)
if(ATOMPLAN_WITH_PERSIST)
  # libatomplan-persist.so: the store under the AtomSpace, OpenCog's storage
  # verbs, the lessons learnt. SQLite (public domain) and libpq (PostgreSQL
  # licence), both linked dynamically.
  pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
  pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
  add_library(atomplan_persist SHARED
    src/persist/sqlite.cc
    src/persist/postgres.cc
    src/persist/store.cc
    src/persist/verbs.cc
    src/persist/belief.cc
    src/persist/lessons.cc
  )
  set_target_properties(atomplan_persist PROPERTIES OUTPUT_NAME atomplan-persist VERSION ${PROJECT_VERSION}
    SOVERSION 0)
  # libpq is loaded when a PostgreSQL store is opened (postgres.cc): its headers only.
  target_include_directories(atomplan_persist PRIVATE ${LIBPQ_INCLUDE_DIRS})
  target_link_libraries(atomplan_persist PUBLIC atomplan_core PRIVATE PkgConfig::SQLITE3 ${CMAKE_DL_LIBS}
    nlohmann_json::nlohmann_json)
  target_compile_definitions(atomplan_persist INTERFACE ATOMPLAN_HAVE_PERSIST=1)
endif()
if(ATOMPLAN_WITH_LANGUAGE)
  # English: Link Grammar (LGPL), linked dynamically; libedit for the shell.
  pkg_check_modules(LINKGRAMMAR REQUIRED IMPORTED_TARGET link-grammar)
  pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
  add_library(atomplan_language
    src/language/link_parser.cc
    src/language/english.cc
    src/language/dialogue.cc
  )
  target_link_libraries(atomplan_language PUBLIC atomplan_core PRIVATE PkgConfig::LINKGRAMMAR)
endif()
if(ATOMPLAN_WITH_PERCEPTION)
  # Perception and acting: apriltag (BSD) and cairo.
  pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  add_library(atomplan_robot
    src/world/world.cc
    src/perception/scene.cc
    src/perception/camera.cc
    src/perception/perception.cc
    src/robot/manipulator.cc
    src/robot/loop.cc
    src/pictures/pictures.cc
  )
  find_library(APRILTAG_UTILS apriltag-utils REQUIRED)  # image_u8_*: Debian ships them apart
  target_link_libraries(atomplan_robot PUBLIC atomplan_language PRIVATE PkgConfig::APRILTAG ${APRILTAG_UTILS}
                        PkgConfig::CAIRO)
endif()

# The program: one `atomplan`, ordinarily (dynamically) linked. The
# subcommands of the optional components (English; perception and acting)
# live in modules beside it, atomplan-language.so and atomplan-perception.so,
# loaded only by the commands that need them: planning does not load Link
# Grammar, cairo and their thirty libraries.
add_library(atomplan_cli STATIC src/cli/app.cc src/cli/plan_command.cc src/cli/export_command.cc src/cli/kb_command.cc
  src/cli/component_options.cc src/cli/paths.cc)
target_link_libraries(atomplan_cli PUBLIC atomplan_core CLI11::CLI11 nlohmann_json::nlohmann_json)
if(ATOMPLAN_WITH_PERSIST)
  target_link_libraries(atomplan_cli PUBLIC atomplan_persist)
endif()
target_compile_definitions(atomplan_cli PRIVATE ATOMPLAN_VERSION="${PROJECT_VERSION}"
  ATOMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(atomplan src/cli/main.cc)
target_link_libraries(atomplan PRIVATE atomplan_cli ${CMAKE_DL_LIBS})
set(ATOMPLAN_MODULE_DIR ${CMAKE_INSTALL_LIBDIR}/atomplan)
target_compile_definitions(atomplan PRIVATE ATOMPLAN_MODULE_DIR="${ATOMPLAN_MODULE_DIR}")
set(ATOMPLAN_MODULES)
if(ATOMPLAN_WITH_LANGUAGE)
  add_library(atomplan-language MODULE src/cli/language_commands.cc src/cli/language_module.cc)
  target_link_libraries(atomplan-language PRIVATE atomplan_cli atomplan_language PkgConfig::LIBEDIT)
  list(APPEND ATOMPLAN_MODULES atomplan-language)
endif()
if(ATOMPLAN_WITH_PERCEPTION)
  add_library(atomplan-perception MODULE src/cli/robot_commands.cc src/cli/serve_command.cc
    src/cli/perception_module.cc)
  # atomplan serve: Debian's cpp-httplib (MIT), built as a shared library.
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  find_package(Threads REQUIRED)
  target_link_libraries(atomplan-perception PRIVATE atomplan_cli atomplan_robot atomplan_service PkgConfig::HTTPLIB
    Threads::Threads)
  list(APPEND ATOMPLAN_MODULES atomplan-perception)
endif()
foreach(m IN LISTS ATOMPLAN_MODULES)
  # Beside the program in the build tree; PREFIX/lib/atomplan installed.
  set_target_properties(${m} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
    INSTALL_RPATH "$ORIGIN/..")
  add_dependencies(atomplan ${m})
endforeach()
set_target_properties(atomplan PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The robot as a service (the ROS nodes and `atomplan serve` front it).
if(ATOMPLAN_WITH_PERCEPTION)
  add_library(atomplan_service STATIC src/service/service.cc)
  target_link_libraries(atomplan_service PUBLIC atomplan_cli atomplan_robot)
endif()

# ROS 1 (Debian's roscpp, actionlib, genmsg/gencpp/genpy): atomplan_node and
# atomplan_sim_node, built when ROS is found (ros/README in README.md "ROS").
option(ATOMPLAN_WITH_ROS "The ROS 1 nodes (roscpp, actionlib), when ROS is installed" ON)
set(ATOMPLAN_ROS_BUILT OFF)
if(ATOMPLAN_WITH_ROS AND ATOMPLAN_WITH_PERCEPTION)
  pkg_check_modules(ROS IMPORTED_TARGET roscpp actionlib)
  find_program(ATOMPLAN_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(ROS_FOUND AND ATOMPLAN_ROS_PYTHON AND EXISTS /usr/lib/gencpp/gen_cpp.py AND EXISTS /usr/lib/genpy/genmsg_py.py
     AND EXISTS /usr/lib/actionlib_msgs/genaction.py)
    set(ATOMPLAN_ROS_BUILT ON)
    set(ATOMPLAN_MSGS_DIR ${CMAKE_BINARY_DIR}/ros)
    file(GLOB ATOMPLAN_MSG_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ros/atomplan_msgs/msg/*.msg
         ${PROJECT_SOURCE_DIR}/ros/atomplan_msgs/srv/*.srv ${PROJECT_SOURCE_DIR}/ros/atomplan_msgs/action/*.action)
    add_custom_command(OUTPUT ${ATOMPLAN_MSGS_DIR}/stamp
      COMMAND ${ATOMPLAN_ROS_PYTHON} ${PROJECT_SOURCE_DIR}/ros/generate_messages.py
              ${PROJECT_SOURCE_DIR}/ros/atomplan_msgs ${ATOMPLAN_MSGS_DIR}
      DEPENDS ${ATOMPLAN_MSG_FILES} ${PROJECT_SOURCE_DIR}/ros/generate_messages.py
      COMMENT "Generating atomplan_msgs (gencpp, genpy)")
    add_custom_target(atomplan_msgs DEPENDS ${ATOMPLAN_MSGS_DIR}/stamp)
    # ROS 1's message headers need C++17 (std::allocator<void>::rebind is gone
    # in C++20): the nodes' ROS layer is C++17 and calls the C++20 service
    # (src/service/service.h) through plain types.
    foreach(node atomplan_node atomplan_sim_node)
      add_executable(${node} ros/${node}.cc)
      add_dependencies(${node} atomplan_msgs)
      set_target_properties(${node} PROPERTIES CXX_STANDARD 17 INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
      target_include_directories(${node} SYSTEM PRIVATE ${ATOMPLAN_MSGS_DIR}/include)
      target_link_libraries(${node} PRIVATE atomplan_service PkgConfig::ROS)
      install(TARGETS ${node} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    endforeach()
    # A ROS package folder for roslaunch (ROS_PACKAGE_PATH=build/ros): its
    # manifest, the launch file, the nodes, the scripts, the domain and examples.
    set(ATOMPLAN_ROS_PKG ${ATOMPLAN_MSGS_DIR}/atomplan)
    file(MAKE_DIRECTORY ${ATOMPLAN_ROS_PKG})
    file(WRITE ${ATOMPLAN_ROS_PKG}/package.xml "<?xml version=\"1.0\"?>\n<package format=\"2\"><name>atomplan</name>"
      "<version>${PROJECT_VERSION}</version><description>atomplan's ROS nodes</description>"
      "<maintainer email=\"atomplan@localhost\">atomplan</maintainer><license>MIT</license></package>\n")
    add_custom_target(atomplan_ros_package ALL
      COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:atomplan_node> ${ATOMPLAN_ROS_PKG}/atomplan_node
      COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:atomplan_sim_node> ${ATOMPLAN_ROS_PKG}/atomplan_sim_node
      COMMAND ${CMAKE_COMMAND} -E create_symlink ${PROJECT_SOURCE_DIR}/ros/scripted_operator.py ${ATOMPLAN_ROS_PKG}/scripted_operator.py
      COMMAND ${CMAKE_COMMAND} -E create_symlink ${PROJECT_SOURCE_DIR}/ros/run_demo.py ${ATOMPLAN_ROS_PKG}/run_demo.py
      COMMAND ${CMAKE_COMMAND} -E create_symlink ${PROJECT_SOURCE_DIR}/ros/launch/paper_demo.launch
              ${ATOMPLAN_ROS_PKG}/paper_demo.launch
      COMMAND ${CMAKE_COMMAND} -E create_symlink ${PROJECT_SOURCE_DIR}/domains ${ATOMPLAN_ROS_PKG}/domains
      COMMAND ${CMAKE_COMMAND} -E create_symlink ${PROJECT_SOURCE_DIR}/examples ${ATOMPLAN_ROS_PKG}/examples
      DEPENDS atomplan_node atomplan_sim_node)
  else()
    message(STATUS "ROS 1 (roscpp, actionlib, gencpp, genpy) not found: the ROS nodes are not built")
  endif()
endif()

# Installation: the program, the core library with its public headers, a
# CMake package (find_package(atomplan)), the domains and examples under
# share/atomplan, and the man page.
include(CMakePackageConfigHelpers)
set(ATOMPLAN_PUBLIC_HEADERS
  atomspace/atom_table.h atomspace/atomspace.h atomspace/handle.h atomspace/truth_value.h atomspace/types.h
  atomspace/value.h
  atomese/reader.h atomese/sexp.h atomese/writer.h
  query/alpha.h query/executor.h query/matcher.h query/pattern.h
  pddl/pddl.h pddl/export.h
  planner/planner.h planner/reason.h planner/search_types.h planner/task.h planner/validate.h
  planner/successors.h planner/state_view.h
  facts/fact.h
  util/result.h util/stop.h)
foreach(h IN LISTS ATOMPLAN_PUBLIC_HEADERS)
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES src/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/atomplan/${dir})
endforeach()
target_include_directories(atomplan_core INTERFACE
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/atomplan>)
install(TARGETS atomplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(ATOMPLAN_MODULES)
  install(TARGETS ${ATOMPLAN_MODULES} LIBRARY DESTINATION ${ATOMPLAN_MODULE_DIR})
endif()
install(TARGETS atomplan_core EXPORT atomplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(ATOMPLAN_WITH_PERSIST)
  foreach(h persist/sql.h persist/store.h persist/verbs.h persist/belief.h persist/lessons.h)
    install(FILES src/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/atomplan/persist)
  endforeach()
  install(TARGETS atomplan_persist EXPORT atomplanTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
install(EXPORT atomplanTargets NAMESPACE atomplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/atomplan)
configure_package_config_file(cmake/atomplanConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/atomplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/atomplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/atomplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/atomplanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/atomplanConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/atomplan)
install(DIRECTORY domains examples web DESTINATION ${CMAKE_INSTALL_DATADIR}/atomplan)
install(FILES docs/atomplan.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

if(ATOMPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()
enable_testing()
add_subdirectory(tests)
if(ATOMPLAN_BENCH)
  add_subdirectory(bench)
endif()
