cmake_minimum_required(VERSION 3.25)
project(fovea VERSION 0.1.0 LANGUAGES CXX)

# Every dependency comes from Debian packages (tools/setup.sh); nothing is
# downloaded at configure time and nothing third-party is vendored.
set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FOVEA_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(FOVEA_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FOVEA_BUILD_TESTS "Build the tests" ON)
option(FOVEA_FUZZ "Build only the libFuzzer targets (clang-19; the fuzz preset, docs/fuzz.md)" OFF)
option(FOVEA_PARSERS_ONLY "Build only the parsers of outside input, their unit tests and the fuzz replay (the asan-parsers preset, tools/asan_parsers.sh)" OFF)

include(cmake/FoveaWarnings.cmake)
include(cmake/FoveaDependencies.cmake)

include(GNUInstallDirs)  # the install layout; engine/core derives share/fovea from bin/ with it

if(FOVEA_BUILD_TESTS)
  enable_testing()  # before any directory that adds tests (tools, examples, game)
endif()

if(FOVEA_FUZZ)
  add_subdirectory(tests/fuzz)  # the parsers' engine sources and the fuzz targets, nothing else
  return()
endif()

if(FOVEA_PARSERS_ONLY)
  # The engine modules the parsers live in (engine/CMakeLists.txt), the mesh
  # readers of tools/assets, and the tests of those only: no GL, no install,
  # no `fovea` CLI, no game, no bench (README, "Sanitizers").
  add_subdirectory(engine)
  add_subdirectory(tools)
  if(FOVEA_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
  return()
endif()

add_subdirectory(engine)
include(cmake/FoveaInstall.cmake)  # cmake --install: fovea::engine, headers, shaders, foveaConfig
add_subdirectory(tools)
add_subdirectory(examples)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/game/CMakeLists.txt)
  add_subdirectory(game)  # fovea-walk
endif()
if(FOVEA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
