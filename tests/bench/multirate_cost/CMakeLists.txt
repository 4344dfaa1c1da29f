# multirate_cost: multi-rate foveated AO's chain next to GD-SSAO's (gaze
# mode) and full-32's on the cathedral G-buffer, gaze centred, in one
# process. Not a ctest test (timings are not asserted); the smoke run below
# only checks it runs, at a tiny size.
add_executable(multirate_cost multirate_cost.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/gbuffer_capture.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/camera_choice.cpp
  ${PROJECT_SOURCE_DIR}/tools/option_text.cpp)
target_link_libraries(multirate_cost PRIVATE fovea::engine fovea::reference fovea_warnings)
target_include_directories(multirate_cost PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(multirate_cost PRIVATE FOVEA_BINARY_DIR="${CMAKE_BINARY_DIR}"
  FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(multirate_cost fovea_assets_generated)
add_test(NAME multirate_cost_smoke COMMAND multirate_cost --size=37x19 --runs=1 --scene=cathedral.json)
set_tests_properties(multirate_cost_smoke PROPERTIES LABELS gpu)
