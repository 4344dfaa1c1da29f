# blur_cost: the bilateral AO blur's cost next to the full 32-sample SSAO pass
# on the cathedral and dragon-box G-buffers. Not a ctest test (timings are not
# asserted); the smoke run below only checks it runs, at a tiny size.
add_executable(blur_cost blur_cost.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/gbuffer_capture.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/camera_choice.cpp
  ${PROJECT_SOURCE_DIR}/tools/option_text.cpp)
target_link_libraries(blur_cost PRIVATE fovea::engine fovea::reference fovea_warnings)
target_include_directories(blur_cost PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(blur_cost PRIVATE FOVEA_BINARY_DIR="${CMAKE_BINARY_DIR}"
  FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(blur_cost fovea_assets_generated)
add_test(NAME blur_cost_smoke COMMAND blur_cost --size=37x19 --runs=1 --scene=cathedral.json --variant=2x2/8x8)
set_tests_properties(blur_cost_smoke PROPERTIES LABELS gpu)
