# Examples of using fovea from another engine; each builds in the default
# build and runs headless in ctest. embed_gdssao also builds as an outside
# project against an installed fovea (consumer/CMakeLists.txt, the ctest
# install_embed_gdssao in tests/gpu/install). Here it also checks against the
# CPU reference, which is not installed.
add_executable(embed_gdssao embed_gdssao.cpp)
target_link_libraries(embed_gdssao PRIVATE fovea::engine fovea::reference fovea_warnings)
target_compile_definitions(embed_gdssao PRIVATE FOVEA_EXAMPLE_CPU_REFERENCE)
if(FOVEA_BUILD_TESTS)
  add_test(NAME example_embed_gdssao COMMAND embed_gdssao)
  set_tests_properties(example_embed_gdssao PROPERTIES LABELS gpu TIMEOUT 120)
  # The other estimator by name (the default one runs above), and a bad name
  # refused with the accepted ones.
  add_test(NAME example_embed_gdssao_gtao COMMAND embed_gdssao --estimator gtao)
  set_tests_properties(example_embed_gdssao_gtao PROPERTIES LABELS gpu TIMEOUT 120)
  # The multi-rate mode: the host reads the upsampled AO; a bad mode refused.
  add_test(NAME example_embed_gdssao_multirate COMMAND embed_gdssao --mode multirate)
  set_tests_properties(example_embed_gdssao_multirate PROPERTIES LABELS gpu TIMEOUT 120)
  add_test(NAME example_embed_gdssao_bad_mode
           COMMAND ${PROJECT_SOURCE_DIR}/tests/gpu/cli/expect_failure.sh
                   "embed_gdssao: --mode: expected gaze, multirate or full, found \"off\""
                   $<TARGET_FILE:embed_gdssao> --mode off)
  set_tests_properties(example_embed_gdssao_bad_mode PROPERTIES LABELS unit TIMEOUT 30)
  add_test(NAME example_embed_gdssao_bad_estimator
           COMMAND ${PROJECT_SOURCE_DIR}/tests/gpu/cli/expect_failure.sh
                   "embed_gdssao: --estimator: expected hemisphere or gtao, found \"hbao\""
                   $<TARGET_FILE:embed_gdssao> --estimator hbao)
  set_tests_properties(example_embed_gdssao_bad_estimator PROPERTIES LABELS unit TIMEOUT 30)
endif()
