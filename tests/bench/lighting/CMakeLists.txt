# lighting_cost: the deferred lighting pass with and without tiled light
# culling, against the full-32 SSAO pass of the same frames, in the
# cathedral. Not a ctest test (timings are not asserted).
add_executable(lighting_cost lighting_cost.cpp)
target_link_libraries(lighting_cost PRIVATE fovea::engine fovea_warnings)
target_include_directories(lighting_cost PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(lighting_cost PRIVATE
  FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FOVEA_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(lighting_cost fovea_assets_generated)
