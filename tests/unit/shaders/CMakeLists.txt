fovea_add_gtest(shader_source_tests LABEL unit
  SOURCES shader_preprocess_test.cpp shader_log_mapping_test.cpp)
# The end-to-end line-mapping test runs glslang on a preprocessed shader.
target_compile_definitions(shader_source_tests PRIVATE
  FOVEA_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")

if(FOVEA_PARSERS_ONLY)
  return()  # no `fovea` CLI to list the variants in the parsers-only build
endif()

# Every variant the passes declare must compile in glslang (desktop GLSL 4.50),
# and at least one must exist so that the test cannot pass vacuously.
add_test(NAME glslang_validates_every_shader_variant
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validate_shaders.sh $<TARGET_FILE:fovea> ${GLSLANG_VALIDATOR})
set_tests_properties(glslang_validates_every_shader_variant PROPERTIES LABELS unit)

# shaders/include/constants.glsl against the C++ constants it mirrors.
fovea_add_gtest(shader_constants_tests LABEL unit SOURCES shader_constants_test.cpp)
