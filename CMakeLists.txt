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
# Source paths as the tree names them (src/query/matcher.cc), in __FILE__
# (ROS's log macros) and debug information alike: nothing built names the
# machine's checkout.
add_compile_options(-ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
if(ATOMPLAN_WERROR)
  add_compile_options(-Werror)
endif()
if(ATOMPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(absl REQUIRED)
find_package(CLI11 REQUIRED)

# The modules, lowest first (docs/architecture.md; tests/layers_test.py holds
# each module to the ones below it). A module is a folder of src/; its sources
# are every .cc in it.
function(atomplan_sources out)
  set(files)
  foreach(dir IN LISTS ARGN)
    file(GLOB found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${dir}/*.cc)
    list(APPEND files ${found})
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# The core library, libatomplan.so: the knowledge base, Atomese, the matcher,
# the planner, PDDL and the public interface (include/atomplan/planner.h),
# what a program embeds and what atomplan's program and modules share.
atomplan_sources(ATOMPLAN_CORE_SOURCES util atomspace atomese query planner/task planner/grounding planner/analysis
  planner/landmarks planner/heuristics planner/search planner pddl api facts)
add_library(atomplan_core SHARED ${ATOMPLAN_CORE_SOURCES})
# The public headers (include/atomplan/) for every user; atomplan's own
# targets also see its internal headers (src/), which are not installed.
target_include_directories(atomplan_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
target_compile_features(atomplan_core PUBLIC cxx_std_20)
set_target_properties(atomplan_core PROPERTIES OUTPUT_NAME atomplan VERSION ${PROJECT_VERSION} SOVERSION 0)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # Calls inside the library bind inside it (clang's default): a shared
  # library costs the planner nothing.
  target_compile_options(atomplan_core PRIVATE -fno-semantic-interposition)
endif()
# The libraries below go into the component modules.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# abseil's containers appear in internal headers only: private to users of the
# installed library, public to atomplan's own targets.
target_link_libraries(atomplan_core PRIVATE absl::flat_hash_map absl::flat_hash_set absl::function_ref absl::hash)
target_link_libraries(atomplan_core INTERFACE
  $<BUILD_INTERFACE:absl::flat_hash_map> $<BUILD_INTERFACE:absl::flat_hash_set> $<BUILD_INTERFACE:absl::function_ref>
  $<BUILD_INTERFACE:absl::hash>)

# The files the program ships, as an installed program finds them beside it
# (util/data_file.h): BUILD/share/atomplan/ links to the source tree's.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/atomplan)
foreach(d domains examples web)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${d} ${CMAKE_BINARY_DIR}/share/atomplan/${d} SYMBOLIC)
endforeach()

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
  atomplan_sources(ATOMPLAN_PERSIST_SOURCES persist)
  add_library(atomplan_persist SHARED ${ATOMPLAN_PERSIST_SOURCES})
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
  atomplan_sources(ATOMPLAN_LANGUAGE_SOURCES language)
  add_library(atomplan_language ${ATOMPLAN_LANGUAGE_SOURCES})
  target_link_libraries(atomplan_language PUBLIC atomplan_core PRIVATE PkgConfig::LINKGRAMMAR)
  if(ATOMPLAN_WITH_PERSIST)
    # The conversation shared through a knowledge base (language/shared_belief.h).
    target_link_libraries(atomplan_language PUBLIC atomplan_persist)
  endif()
endif()
if(ATOMPLAN_WITH_PERCEPTION)
  # Perception and acting: apriltag (BSD) and cairo.
  pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  atomplan_sources(ATOMPLAN_ROBOT_SOURCES world perception pictures robot)
  add_library(atomplan_robot ${ATOMPLAN_ROBOT_SOURCES})
  find_library(APRILTAG_UTILS apriltag-utils REQUIRED)  # image_u8_*: Debian ships them apart
  target_link_libraries(atomplan_robot PUBLIC atomplan_language PRIVATE PkgConfig::APRILTAG ${APRILTAG_UTILS}
                        PkgConfig::CAIRO)
  if(ATOMPLAN_WITH_PERSIST)
    # The loop with a knowledge base's lessons (robot/loop.h, run_with_lessons).
    target_link_libraries(atomplan_robot PUBLIC atomplan_persist)
  endif()
endif()

# The program: one `atomplan`, ordinarily (dynamically) linked. The
# subcommands of the optional components (English; perception and acting)
# live in modules beside it, atomplan-language.so and atomplan-perception.so,
# loaded only by the commands that need them: planning does not load Link
# Grammar, cairo and their thirty libraries.
add_library(atomplan_cli STATIC src/cli/app.cc src/cli/options.cc src/cli/plan_command.cc src/cli/export_command.cc
  src/cli/kb_command.cc)
target_link_libraries(atomplan_cli PUBLIC atomplan_core CLI11::CLI11 nlohmann_json::nlohmann_json)
if(ATOMPLAN_WITH_PERSIST)
  target_link_libraries(atomplan_cli PUBLIC atomplan_persist)
endif()
target_compile_definitions(atomplan_cli PRIVATE ATOMPLAN_VERSION="${PROJECT_VERSION}")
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
  # Its interface (service.h) is plain C++17 for the ROS nodes: the libraries
  # below it are its own (PRIVATE), so their C++20 does not reach the nodes.
  atomplan_sources(ATOMPLAN_SERVICE_SOURCES service)
  add_library(atomplan_service STATIC ${ATOMPLAN_SERVICE_SOURCES})
  target_link_libraries(atomplan_service PRIVATE atomplan_robot atomplan_language atomplan_core)
  if(ATOMPLAN_WITH_PERSIST)
    target_link_libraries(atomplan_service PRIVATE atomplan_persist)
  endif()
  target_include_directories(atomplan_service INTERFACE ${PROJECT_SOURCE_DIR}/src)
endif()

# ROS 1 (Debian's roscpp, actionlib, genmsg/gencpp/genpy): atomplan_node and
# atomplan_sim_node, built when ROS is found (docs/ros.md).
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
# The public interface is exactly include/atomplan/ (atomplan/planner.h and
# the headers it includes); everything in src/ stays internal.
install(DIRECTORY include/atomplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS atomplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(ATOMPLAN_MODULES)
  install(TARGETS ${ATOMPLAN_MODULES} LIBRARY DESTINATION ${ATOMPLAN_MODULE_DIR})
endif()
install(TARGETS atomplan_core EXPORT atomplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(ATOMPLAN_WITH_PERSIST)
  # The program and its modules load it; it is not part of the public interface.
  install(TARGETS atomplan_persist LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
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
