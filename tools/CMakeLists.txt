# The `fovea` command-line tool. Each subcommand is one file in commands/
# that registers itself and its options (see cli.hpp), so adding one touches
# no shared file. CLI11 parses the command line; it is used here and in
# game/'s entry point only.
if(FOVEA_PARSERS_ONLY)
  include(${CMAKE_CURRENT_SOURCE_DIR}/assets/CMakeLists.txt)  # the mesh readers only
  return()
endif()
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)  # shared by render, aoref, bench
add_executable(fovea main.cpp cli.cpp option_text.cpp ${command_sources} ${bench_sources})
target_link_libraries(fovea PRIVATE fovea::engine fovea::reference CLI11::CLI11 fovea_warnings)
target_include_directories(fovea PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
include(${CMAKE_CURRENT_SOURCE_DIR}/assets/CMakeLists.txt)
