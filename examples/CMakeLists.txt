# Examples of using fovea from another engine; each builds in the default
# build and runs headless in ctest.
add_executable(embed_gdssao embed_gdssao.cpp)
target_link_libraries(embed_gdssao PRIVATE fovea::engine fovea_warnings)
target_include_directories(embed_gdssao PRIVATE ${PROJECT_SOURCE_DIR})
if(FOVEA_BUILD_TESTS)
  add_test(NAME example_embed_gdssao COMMAND embed_gdssao)
  set_tests_properties(example_embed_gdssao PROPERTIES LABELS gpu TIMEOUT 120)
endif()
