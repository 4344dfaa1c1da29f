# Bad input to the CLI on the headless context: a clear message, a non-zero
# exit, never a crash.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)
set(fovea $<TARGET_FILE:fovea>)
function(fovea_cli_failure name regex)
  add_test(NAME cli_${name} COMMAND ${expect} ${regex} ${ARGN})
  set_tests_properties(cli_${name} PROPERTIES LABELS gpu TIMEOUT 60)
endfunction()

fovea_cli_failure(no_gl45 "cannot create an OpenGL 4.5 core context.*driver offers GL 3.3.*Install Mesa"
  ${CMAKE_COMMAND} -E env MESA_GL_VERSION_OVERRIDE=3.3 ${fovea} demo-frame --out ${CMAKE_CURRENT_BINARY_DIR}/never.png)
fovea_cli_failure(missing_shader_dir "shader program 'demo_scene': .*/no-such-dir/fullscreen.vert: file not found"
  ${CMAKE_COMMAND} -E env FOVEA_SHADER_DIR=/no-such-dir ${fovea} demo-frame --out ${CMAKE_CURRENT_BINARY_DIR}/never.png)
fovea_cli_failure(empty_size "--size: expected WIDTHxHEIGHT" ${fovea} demo-frame --size 0x5)
fovea_cli_failure(oversized_frame "above GL_MAX_TEXTURE_SIZE"
  ${fovea} demo-frame --size 100000x8 --out ${CMAKE_CURRENT_BINARY_DIR}/never.png)
fovea_cli_failure(unwritable_output "/no-such-dir/x.png: writing failed" ${fovea} demo-frame --size 8x8 --out /no-such-dir/x.png)
fovea_cli_failure(unknown_option "unknown option --bogus" ${fovea} demo-frame --bogus 1)
fovea_cli_failure(unknown_command "unknown command" ${fovea} no-such-command)

# The demo frame itself renders and is written (image_tests cover PNG read-back).
add_test(NAME cli_demo_frame_writes_png
         COMMAND ${fovea} demo-frame --size 96x54 --out ${CMAKE_CURRENT_BINARY_DIR}/demo.png)
set_tests_properties(cli_demo_frame_writes_png PROPERTIES LABELS gpu TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "wrote .*demo.png \\(96x54\\)")

# `fovea render` times frames after its warm-up, and every printed time names
# the frames it is from (check_render_timing.sh builds the expected text from
# the --warmup and --frames it passes).
add_test(NAME cli_render_times_name_their_frames
         COMMAND ${PROJECT_SOURCE_DIR}/tests/gpu/bench/expect.sh 0 "^render times name their frames$"
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_render_timing.sh ${fovea}
                 ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/render_timing)
set_tests_properties(cli_render_times_name_their_frames PROPERTIES LABELS gpu TIMEOUT 120)

# The README's look pictures (docs/images/look_*.png) are what
# tools/look_pictures.sh renders from this build.
add_test(NAME readme_look_pictures_are_current
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_look_pictures.sh ${fovea} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/look_pictures)
set_tests_properties(readme_look_pictures_are_current PROPERTIES LABELS gpu TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "the look pictures are current")

# The README's pictures of the idea (tools/idea_pictures.sh): the frame, its
# AO and its per-pixel budget with the gaze, and the game's window with its
# HUD (under Xvfb; compared outside the HUD, whose frame rate changes).
add_test(NAME readme_idea_pictures_are_current
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_idea_pictures.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/idea_pictures)
set_tests_properties(readme_idea_pictures_are_current PROPERTIES LABELS "gpu;window" TIMEOUT 300
                     RESOURCE_LOCK xvfb PASS_REGULAR_EXPRESSION "the idea pictures are current")

# A GL error fails the program (exit 3, the count and the first error named;
# engine/gpu/debug.hpp), so every ctest that runs an executable fails on one:
# FOVEA_PROVOKE_GL_ERROR=1 makes one invalid call where debug output is
# turned on. On a debug context (demo-frame, fovea-walk) and on the plain one
# that aoref and bench create.
fovea_cli_failure(gl_error_fails_demo_frame
  "fovea demo-frame: 1 GL error, the first in \\[FOVEA_PROVOKE_GL_ERROR\\]: .*GL_INVALID"
  ${CMAKE_COMMAND} -E env FOVEA_PROVOKE_GL_ERROR=1
  ${fovea} demo-frame --size 16x9 --out ${CMAKE_CURRENT_BINARY_DIR}/gl_error.png)
fovea_cli_failure(gl_error_fails_aoref
  "fovea aoref: 1 GL error, the first in \\[FOVEA_PROVOKE_GL_ERROR\\]: .*GL_INVALID"
  ${CMAKE_COMMAND} -E env FOVEA_PROVOKE_GL_ERROR=1
  ${fovea} aoref --scene ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json --res 8x8 --rays 1
  --build-dir ${CMAKE_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/gl_error.exr)
fovea_cli_failure(gl_error_fails_fovea_walk
  "fovea-walk: 1 GL error, the first in \\[FOVEA_PROVOKE_GL_ERROR\\]: .*GL_INVALID"
  ${CMAKE_COMMAND} -E env FOVEA_PROVOKE_GL_ERROR=1
  $<TARGET_FILE:fovea-walk> --headless --camera tour --gaze synthetic --frames 1 --width 32
  --height 18 --out ${CMAKE_CURRENT_BINARY_DIR}/gl_error_tour
  --scene ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json --build-dir ${CMAKE_BINARY_DIR})
