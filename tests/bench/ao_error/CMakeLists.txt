# ao_error: SSAO's error against ray-traced AO decomposed into the
# screen-space limit (height-field AO) and the estimator's choices
# (docs/ssao.md "Where SSAO's error comes from"). The full run (1280x720,
# 256 rays, both scenes, 3 cameras each) takes many minutes and is not a
# ctest test; the smoke run below checks one tiny view.
add_executable(ao_error ao_error.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/gbuffer_capture.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/camera_choice.cpp
  ${PROJECT_SOURCE_DIR}/tools/option_text.cpp)
target_link_libraries(ao_error PRIVATE fovea::engine fovea::reference fovea_warnings)
target_include_directories(ao_error PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(ao_error PRIVATE FOVEA_BINARY_DIR="${CMAKE_BINARY_DIR}"
  FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(ao_error fovea_assets_generated)
add_test(NAME ao_error_smoke COMMAND ao_error --size=64x36 --rays=16 --scene=cathedral.json --cameras=1)
set_tests_properties(ao_error_smoke PROPERTIES LABELS gpu)
