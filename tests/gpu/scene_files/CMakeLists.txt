# Every program that loads scenes goes through scene::loadScene, which sets
# every documented placeholder: `fovea render` run in the scene's folder on a
# file named without a folder (${scene_dir} used to be unset there).
set(scenes ${PROJECT_SOURCE_DIR}/tests/data/scenes)
add_test(NAME scene_file_render_sets_scene_dir
         COMMAND $<TARGET_FILE:fovea> render --scene every_key.json --build-dir ${scenes}
                 --res 96x54 --out ${CMAKE_CURRENT_BINARY_DIR}/every_key.png
         WORKING_DIRECTORY ${scenes})
set_tests_properties(scene_file_render_sets_scene_dir PROPERTIES LABELS gpu TIMEOUT 60
  PASS_REGULAR_EXPRESSION "scene: every key \\(the active camera\\); 4 draws.*wrote .*every_key.png \\(96x54\\)")
