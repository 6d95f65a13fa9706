cmake_minimum_required(VERSION 3.25)
project(atomplan VERSION 0.1 LANGUAGES CXX)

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
# A section per function, so that the linker can lay the program's hot code
# out together (below).
add_compile_options(-ffunction-sections)
if(ATOMPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(absl REQUIRED)
# Debian ships abseil as ~30 small shared libraries; resolving them costs a
# couple of milliseconds at every start, which matters for a planner that a
# robot calls in its loop. Link the static archives instead (same package).
option(ATOMPLAN_STATIC_ABSL "Link abseil's static archives" ON)
if(ATOMPLAN_STATIC_ABSL)
  get_property(_absl_targets DIRECTORY PROPERTY IMPORTED_TARGETS)
  foreach(_t IN LISTS _absl_targets)
    if(NOT _t MATCHES "^absl::")
      continue()
    endif()
    get_target_property(_type ${_t} TYPE)
    if(NOT _type STREQUAL "SHARED_LIBRARY")
      continue()
    endif()
    foreach(_cfg NONE NOCONFIG RELEASE)
      get_target_property(_loc ${_t} IMPORTED_LOCATION_${_cfg})
      if(_loc)
        string(REGEX REPLACE "\\.so(\\.[0-9.]+)?$" ".a" _static "${_loc}")
        if(EXISTS "${_static}")
          set_target_properties(${_t} PROPERTIES IMPORTED_LOCATION_${_cfg} "${_static}")
        endif()
      endif()
    endforeach()
  endforeach()
endif()
find_package(CLI11 REQUIRED)

add_library(atomplan_core
  src/atomspace/types.cc
  src/atomspace/atom_table.cc
  src/atomspace/atomspace.cc
  src/atomese/sexp.cc
  src/atomese/reader.cc
  src/atomese/writer.cc
  src/query/pattern.cc
  src/query/opencog_order.cc
  src/query/alpha.cc
  src/query/matcher.cc
  src/query/executor.cc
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
  src/planner/search.cc
  src/planner/search_factory.cc
  src/planner/plan_shortening.cc
  src/planner/landmarks.cc
  src/planner/goal_agenda.cc
  src/planner/validate.cc
  src/planner/planner.cc
  src/facts/fact.cc
  src/util/memory.cc
)
target_include_directories(atomplan_core PUBLIC src)
target_link_libraries(atomplan_core PUBLIC absl::flat_hash_map absl::flat_hash_set absl::function_ref absl::hash)

# English: Link Grammar (LGPL), linked dynamically.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LINKGRAMMAR REQUIRED IMPORTED_TARGET link-grammar)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
add_library(atomplan_language
  src/language/link_parser.cc
  src/language/english.cc
  src/language/dialogue.cc
)
target_link_libraries(atomplan_language PUBLIC atomplan_core PRIVATE PkgConfig::LINKGRAMMAR)

# Perception and acting: apriltag (BSD) and cairo.
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(atomplan_robot
  src/world/world.cc
  src/perception/scene.cc
  src/perception/camera.cc
  src/perception/perception.cc
  src/robot/executor.cc
  src/robot/loop.cc
  src/pictures/pictures.cc
)
find_library(APRILTAG_UTILS apriltag-utils REQUIRED)  # image_u8_*: Debian ships them apart
target_link_libraries(atomplan_robot PUBLIC atomplan_language PRIVATE PkgConfig::APRILTAG ${APRILTAG_UTILS} PkgConfig::CAIRO)

find_package(nlohmann_json REQUIRED)
# The command line, shared by the lean program and the extras module.
add_library(atomplan_cli STATIC src/cli/app.cc src/cli/plan_command.cc src/cli/export_command.cc
  src/cli/extra_options.cc)
target_link_libraries(atomplan_cli PUBLIC atomplan_core CLI11::CLI11 nlohmann_json::nlohmann_json)
# The program is static (no shared library at all); English, perception and pictures live in
# atomplan-extras, which it runs for the commands that need them (src/cli/main.cc).
add_executable(atomplan src/cli/main.cc)
target_link_libraries(atomplan PRIVATE atomplan_cli)
# A static program: no dynamic loader, no relocations, fewer pages to fault
# in; a robot's loop starts it for every plan (about 1.5 ms of its 8 here).
if(NOT ATOMPLAN_SANITIZE)
  target_link_options(atomplan PRIVATE -static)
  # The functions a planning run executes (src/cli/hot-symbols.txt, made by
  # scripts/hot-symbols.sh), laid out together by lld: a run touches ~0.8 MB
  # of the 2.8 MB of code instead of pages all over it, and every 64 KB of
  # code first touched is a page fault of ~15 us on a virtual machine.
  find_program(ATOMPLAN_LLD ld.lld)
  if(ATOMPLAN_LLD)
    target_link_options(atomplan PRIVATE -fuse-ld=lld
      -Wl,--symbol-ordering-file=${CMAKE_CURRENT_SOURCE_DIR}/src/cli/hot-symbols.txt
      -Wl,--no-warn-symbol-ordering)
    set_property(TARGET atomplan APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/hot-symbols.txt)
  endif()
endif()
add_executable(atomplan-extras src/cli/extras_main.cc src/cli/language_commands.cc src/cli/robot_commands.cc)
target_link_libraries(atomplan-extras PRIVATE atomplan_cli atomplan_robot PkgConfig::LIBEDIT)
add_dependencies(atomplan atomplan-extras)

if(ATOMPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()
enable_testing()
add_subdirectory(tests)
if(ATOMPLAN_BENCH)
  add_subdirectory(bench)
endif()
