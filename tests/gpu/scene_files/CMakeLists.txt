# Every program that loads scenes goes through scene::loadScene, which sets
# every documented placeholder: `fovea render` run in the scene's folder on a
# file named without a folder (${scene_dir} used to be unset there).
set(scenes ${PROJECT_SOURCE_DIR}/tests/data/scenes)
add_test(NAME scene_file_render_sets_scene_dir
         COMMAND $<TARGET_FILE:fovea> render --scene every_key.json --build-dir ${scenes}
                 --res 96x54 --out ${CMAKE_CURRENT_BINARY_DIR}/every_key.png
         WORKING_DIRECTORY ${scenes})
set_tests_properties(scene_file_render_sets_scene_dir PROPERTIES LABELS gpu TIMEOUT 60
  PASS_REGULAR_EXPRESSION "scene: every key \\(the active camera\\); 4 draws.*ao estimator: gtao, radius 0.75 m, intensity 2\n.*wrote .*every_key.png \\(96x54\\)")

# The scene's "ao" (gtao, 0.75 m, intensity 2) under the command line's
# choice: each option replaces its value, GD-SSAO with either estimator.
add_test(NAME scene_file_render_ao_options_override_the_scene
         COMMAND $<TARGET_FILE:fovea> render --scene every_key.json --build-dir ${scenes}
                 --res 64x36 --ao gaze --ao-estimator hemisphere --ao-radius 0.3 --ao-intensity 1.5
                 --out ${CMAKE_CURRENT_BINARY_DIR}/every_key_hemisphere.png
         WORKING_DIRECTORY ${scenes})
set_tests_properties(scene_file_render_ao_options_override_the_scene PROPERTIES LABELS gpu
  TIMEOUT 60 PASS_REGULAR_EXPRESSION "ao: gaze.*ao estimator: hemisphere, radius 0.3 m, intensity 1.5\n.*wrote .*\\(64x36\\)")
add_test(NAME scene_file_render_gtao_gaze
         COMMAND $<TARGET_FILE:fovea> render --scene every_key.json --build-dir ${scenes}
                 --res 64x36 --ao gaze --ao-estimator gtao --ao-intensity 1
                 --out ${CMAKE_CURRENT_BINARY_DIR}/every_key_gtao.png
         WORKING_DIRECTORY ${scenes})
set_tests_properties(scene_file_render_gtao_gaze PROPERTIES LABELS gpu TIMEOUT 60
  PASS_REGULAR_EXPRESSION "ao: gaze.*ao estimator: gtao, radius 0.75 m, intensity 1\n.*pass gtao.*wrote .*\\(64x36\\)")

# The multi-rate mode (issue 16) through `fovea render`: the rate view, and
# full mode at half resolution (its passes run on the rate grid).
add_test(NAME scene_file_render_multirate_rate_view
         COMMAND $<TARGET_FILE:fovea> render --scene every_key.json --build-dir ${scenes}
                 --res 96x64 --ao multirate --view rate
                 --out ${CMAKE_CURRENT_BINARY_DIR}/every_key_rate.png
         WORKING_DIRECTORY ${scenes})
set_tests_properties(scene_file_render_multirate_rate_view PROPERTIES LABELS gpu TIMEOUT 60
  PASS_REGULAR_EXPRESSION "ao: multirate, view: rate\n.*ao on rate grids: 16 px tiles, each at the rate the eye needs there\n.*pass ao rate tiles .*wrote .*\\(96x64\\)")
# The scene's GTAO runs on the rate grids too (issue 28), and the gaze
# budget at half resolution with a frame divisor.
add_test(NAME scene_file_render_multirate_gtao
         COMMAND $<TARGET_FILE:fovea> render --scene every_key.json --build-dir ${scenes}
                 --res 64x36 --ao multirate --ao-estimator gtao
                 --out ${CMAKE_CURRENT_BINARY_DIR}/every_key_multirate_gtao.png
         WORKING_DIRECTORY ${scenes})
set_tests_properties(scene_file_render_multirate_gtao PROPERTIES LABELS gpu TIMEOUT 60
  PASS_REGULAR_EXPRESSION "ao: multirate, view: final\n.*ao estimator: gtao.*pass gtao rate 1 .*wrote .*\\(64x36\\)")
add_test(NAME scene_file_render_gaze_at_half_rate_divided
         COMMAND $<TARGET_FILE:fovea> render --scene every_key.json --build-dir ${scenes}
                 --res 64x36 --ao gaze --ao-rate 2 --ao-temporal --ao-frame-divisor 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/every_key_gaze_half.png
         WORKING_DIRECTORY ${scenes})
set_tests_properties(scene_file_render_gaze_at_half_rate_divided PROPERTIES LABELS gpu TIMEOUT 60
  PASS_REGULAR_EXPRESSION "every tile at 1/2\n.*pass ao reproject .*pass gtao rate 2 .*pass ao temporal .*wrote .*\\(64x36\\)")
add_test(NAME scene_file_render_full_at_half_rate
         COMMAND $<TARGET_FILE:fovea> render --scene every_key.json --build-dir ${scenes}
                 --res 96x64 --ao full --ao-rate 2 --ao-estimator hemisphere --view ao
                 --out ${CMAKE_CURRENT_BINARY_DIR}/every_key_half.png
         WORKING_DIRECTORY ${scenes})
set_tests_properties(scene_file_render_full_at_half_rate PROPERTIES LABELS gpu TIMEOUT 60
  PASS_REGULAR_EXPRESSION "ao: full, view: ao\n.*every tile at 1/2\n.*pass ssao rate 2 .*wrote .*\\(96x64\\)")

# Temporal accumulation through `fovea render`: the frames of a still camera
# accumulate (2 warm-up + 4 timed), and the history-weight view shows it.
add_test(NAME scene_file_render_temporal_history_view
         COMMAND $<TARGET_FILE:fovea> render --scene every_key.json --build-dir ${scenes}
                 --res 96x64 --ao gaze --ao-estimator hemisphere --ao-temporal --frames 4
                 --view history --out ${CMAKE_CURRENT_BINARY_DIR}/every_key_history.png
         WORKING_DIRECTORY ${scenes})
set_tests_properties(scene_file_render_temporal_history_view PROPERTIES LABELS gpu TIMEOUT 60
  PASS_REGULAR_EXPRESSION "ao: gaze, view: history\n.*ao temporal: 6 frames accumulated, cap 128 samples, frame divisor 1\n.*pass ao temporal .*wrote .*\\(96x64\\)")
