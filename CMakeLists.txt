cmake_minimum_required(VERSION 3.25)
project(spaplan VERSION 0.1.0 DESCRIPTION "Mission planner for teams of unmanned vehicles (SPA)" LANGUAGES CXX)

# Prefixed options (fmt style) so the project can be embedded without clashes.
option(SPAPLAN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SPAPLAN_BUILD_BENCH "Build the Google Benchmark targets in bench/" OFF)
option(SPAPLAN_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(SPAPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPAPLAN_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SPAPLAN_CCACHE "Compile through ccache when it is installed" ON)
option(SPAPLAN_UNITY_BUILD "Compile each target's sources in batches of 8 (a unity build; CMAKE_UNITY_BUILD wins when set)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A unity build compiles a third of the translation units, each a batch of
# a target's sources: a cold build (CI's) takes about a third less CPU
# (docs/reliability.md, "CI time"). An edit recompiles its whole batch, so
# a developer may prefer -DSPAPLAN_UNITY_BUILD=OFF. A batch can hide a
# missing #include (an earlier file of the batch had it): CI's fuzz build
# compiles the input readers' libraries (spec, mission, schedule, interop)
# one file at a time, and a non-unity build shows the rest.
if(SPAPLAN_UNITY_BUILD AND NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# ccache keyed on paths relative to this source tree and not on the build
# folder, so a fresh clone elsewhere (CI's) reuses what an earlier build of
# the same sources compiled (docs/reliability.md, "CI time").
if(SPAPLAN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(SPAPLAN_CCACHE_PROGRAM ccache)
  if(SPAPLAN_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
        ${SPAPLAN_CCACHE_PROGRAM})
  endif()
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(CLI11 2 REQUIRED)
# The Python module's option; it turns on -fPIC when the module is built.
include(python/options.cmake)

# Warnings for our own targets only (never for the imported libraries).
add_library(spaplan_warnings INTERFACE)
target_compile_options(spaplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(SPAPLAN_WERROR)
  target_compile_options(spaplan_warnings INTERFACE -Werror)
endif()
# GCC 12 at -O3 (Release, what CI builds) reports false positives inside
# std::string (-Wrestrict in operator+, GCC PR 105329; -Wmaybe-uninitialized
# in SSO copies, PR 105562): still shown, but not fatal under -Werror.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(spaplan_warnings INTERFACE -Wno-error=restrict -Wno-error=maybe-uninitialized)
endif()
if(SPAPLAN_SANITIZE)
  # ASan + UBSan on every target; UB is not recoverable (the first report
  # aborts the process, so the test fails), nor is ASan (never is).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Line tables are all a sanitizer report needs (functions and lines in its
  # stack traces): -g1 in place of -g saves a quarter of this build's compile
  # time and changes no code (docs/reliability.md, "CI time").
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
  # -O1, what the ASan documentation recommends for it: a quarter to a third
  # less compile time per translation unit than -O2, reports just as exact
  # (docs/reliability.md, "CI time"). Release builds keep their -O3.
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-O1>)
  # ctest reads this script before running any test and sets the sanitizer
  # options in its environment (unless already set): leak checking with the
  # documented third-party suppressions, stack traces, halt on UB.
  set(SPAPLAN_SANITIZER_ENV ${PROJECT_BINARY_DIR}/spaplan_sanitizer_env.cmake)
  configure_file(${PROJECT_SOURCE_DIR}/tests/reliability/sanitizer_env.cmake.in ${SPAPLAN_SANITIZER_ENV} @ONLY)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${SPAPLAN_SANITIZER_ENV})
endif()

# spaplan_add_library(NAME SOURCES...): the library of folder NAME/, target
# spaplan_NAME (alias spaplan::NAME), public headers in NAME/include,
# compiled with our warnings (in this build only: the installed package,
# cmake/install.cmake, exports it as spaplan::NAME without them). Its
# dependencies are the folder's own lines.
function(spaplan_add_library name)
  add_library(spaplan_${name} ${ARGN})
  add_library(spaplan::${name} ALIAS spaplan_${name})
  target_include_directories(spaplan_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:include>)
  target_link_libraries(spaplan_${name} PRIVATE $<BUILD_INTERFACE:spaplan_warnings>)
endfunction()

add_subdirectory(spec)
add_subdirectory(mission)
add_subdirectory(schedule)
add_subdirectory(bnb)
add_subdirectory(lns)
add_subdirectory(interop)
add_subdirectory(render)
add_subdirectory(flight)
add_subdirectory(solvers)
add_subdirectory(colgen)
add_subdirectory(formulation)
# Always: the CLI's `bench` and `generate` use its library; its Google
# Benchmark targets are inside, behind SPAPLAN_BUILD_BENCH.
add_subdirectory(pipeline)
add_subdirectory(api)
add_subdirectory(bench)
if(SPAPLAN_PYTHON_MODULE)
  add_subdirectory(python)
endif()
add_subdirectory(replan)
add_subdirectory(service)
add_subdirectory(app)

# `cmake --install`: headers, libraries, the executable and the CMake
# package (find_package(spaplan), docs/api.md).
include(cmake/install.cmake)

if(SPAPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SPAPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
