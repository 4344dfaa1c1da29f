# temporal_cost: the temporal accumulation pass's cost next to the SSAO
# pass's (full-32 and gaze) on the cathedral G-buffer, in one process. Not a
# ctest test (timings are not asserted); the smoke run below only checks it
# runs, at a tiny size.
add_executable(temporal_cost temporal_cost.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/gbuffer_capture.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/camera_choice.cpp
  ${PROJECT_SOURCE_DIR}/tools/option_text.cpp)
target_link_libraries(temporal_cost PRIVATE fovea::engine fovea::reference fovea_warnings)
target_include_directories(temporal_cost PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(temporal_cost PRIVATE FOVEA_BINARY_DIR="${CMAKE_BINARY_DIR}"
  FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(temporal_cost fovea_assets_generated)
add_test(NAME temporal_cost_smoke COMMAND temporal_cost --size=37x19 --runs=1)
set_tests_properties(temporal_cost_smoke PROPERTIES LABELS gpu)
