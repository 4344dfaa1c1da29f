# The command lines of `fovea` and `fovea-walk` (CLI11): --help on every
# subcommand, and what a bad command line answers. No GL context is made.
fovea_add_gtest(option_text_tests LABEL unit
  SOURCES option_text_test.cpp ${PROJECT_SOURCE_DIR}/tools/option_text.cpp)

set(help ${CMAKE_CURRENT_SOURCE_DIR}/expect_help.sh)
set(failure ${PROJECT_SOURCE_DIR}/tests/gpu/cli/expect_failure.sh)
set(walk $<TARGET_FILE:fovea-walk>)

# cli_help_NAME: `PROGRAM ARGS... --help` exits 0 and lists each WORD.
function(cli_help name)
  add_test(NAME cli_help_${name} COMMAND ${help} ${ARGN})
  set_tests_properties(cli_help_${name} PROPERTIES LABELS unit TIMEOUT 30)
endfunction()

cli_help(walk ${walk} -- "Usage: fovea-walk" --scene --gaze --camera --ao --width --height
  --fullscreen --no-vsync --frames --script --out --build-dir --headless --every)

# cli_refuses_NAME: the command fails (no crash) with a message matching REGEX.
function(cli_refuses name regex)
  add_test(NAME cli_refuses_${name} COMMAND ${failure} ${regex} ${ARGN})
  set_tests_properties(cli_refuses_${name} PROPERTIES LABELS unit TIMEOUT 30)
endfunction()

cli_refuses(walk_unknown_option "fovea-walk: .*not expected: --bogus" ${walk} --bogus)
cli_refuses(walk_bad_width "fovea-walk: --width: Value 10 not in range 16 to 8192" ${walk} --width 10)
cli_refuses(walk_bad_ao "fovea-walk: --ao: expected off, full or gaze, found \"x\"" ${walk} --ao x)
