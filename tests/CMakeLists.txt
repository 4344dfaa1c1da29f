include(GoogleTest)

# fovea_add_gtest(NAME LABEL unit|gpu|numerics SOURCES a.cpp ... [LIBS x ...])
# (label gpu: runs on the headless EGL context, see tests/gpu/support)
# One executable per module; every TEST becomes its own ctest entry with the label.
function(fovea_add_gtest name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # The parsers-only build has no fovea::reference (nor GL, nor image/).
  if(NOT FOVEA_PARSERS_ONLY)
    target_link_libraries(${name} PRIVATE fovea::reference)
  endif()
  target_link_libraries(${name} PRIVATE fovea::engine fovea_warnings GTest::gtest GTest::gmock
                                        ${ARG_LIBS})
  # gpu tests share a main that makes the headless context and fails on GL errors.
  if(ARG_LABEL STREQUAL "gpu")
    target_link_libraries(${name} PRIVATE fovea_gl_test_main)
  else()
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FOVEA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(fuzz)  # the fuzz targets' replay drivers (docs/fuzz.md)

if(FOVEA_PARSERS_ONLY)
  # The parsers' unit tests (tools/asan_parsers.sh lists the executables it
  # expects). Not limits/: its tests skip themselves under the sanitizers.
  foreach(dir core scene gaze shaders assets)
    add_subdirectory(unit/${dir})
  endforeach()
  return()
endif()

add_subdirectory(gpu/support)

# Each module's tests live in tests/<kind>/<module>/ (kind: unit, gpu, numerics, bench) with their own CMakeLists.txt.
file(GLOB test_lists CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/*/CMakeLists.txt
  ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*/CMakeLists.txt
  ${CMAKE_CURRENT_SOURCE_DIR}/numerics/*/CMakeLists.txt
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/*/CMakeLists.txt)
list(REMOVE_ITEM test_lists ${CMAKE_CURRENT_SOURCE_DIR}/gpu/support/CMakeLists.txt)
foreach(list ${test_lists})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
