# ao_cost: the horizon-based estimator (GTAO) next to the hemisphere SSAO at
# equal budgets on the cathedral and dragon-box G-buffers. Not a ctest test
# (timings are not asserted); the smoke run below only checks it runs.
add_executable(ao_cost ao_cost.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/gbuffer_capture.cpp
  ${PROJECT_SOURCE_DIR}/tools/bench/camera_choice.cpp
  ${PROJECT_SOURCE_DIR}/tools/option_text.cpp)
target_link_libraries(ao_cost PRIVATE fovea::engine fovea::reference fovea_warnings)
target_include_directories(ao_cost PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(ao_cost PRIVATE FOVEA_BINARY_DIR="${CMAKE_BINARY_DIR}"
  FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(ao_cost fovea_assets_generated)
add_test(NAME ao_cost_smoke COMMAND ao_cost --size=37x19 --runs=1 --scene=cathedral.json --samples=8)
set_tests_properties(ao_cost_smoke PROPERTIES LABELS gpu)
