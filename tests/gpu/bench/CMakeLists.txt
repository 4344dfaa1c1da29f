# `fovea bench` end to end at a tiny size (64x36, 2 frames, 16 rays): every
# promised file is written. No timing is asserted.
add_test(NAME bench_writes_every_file
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_output.sh ${CMAKE_CURRENT_BINARY_DIR}/out
                 $<TARGET_FILE:fovea> bench --scene ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json
                 --cameras 0 --res 64x36 --gaze center --frames 2 --warmup 0 --rays 16)
set_tests_properties(bench_writes_every_file PROPERTIES LABELS gpu TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "bench output complete")
add_test(NAME bench_rejects_unknown_gaze
         COMMAND $<TARGET_FILE:fovea> bench --gaze nowhere --out ${CMAKE_CURRENT_BINARY_DIR}/never)
set_tests_properties(bench_rejects_unknown_gaze PROPERTIES LABELS gpu TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "--gaze: expected center, corners or trace:FILE")
add_test(NAME bench_replays_a_gaze_trace
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_trace.sh $<TARGET_FILE:fovea>
                 ${CMAKE_CURRENT_BINARY_DIR}/trace ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json)
set_tests_properties(bench_replays_a_gaze_trace PROPERTIES LABELS gpu TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "trace replayed at")
add_test(NAME bench_rejects_a_missing_trace
         COMMAND $<TARGET_FILE:fovea> bench --gaze center,trace:/nonexistent/walk.csv
                 --out ${CMAKE_CURRENT_BINARY_DIR}/never)
set_tests_properties(bench_rejects_a_missing_trace PROPERTIES LABELS gpu TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "--gaze: .*/nonexistent/walk.csv")
add_test(NAME bench_scenes_do_not_share_gpu_meshes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_scenes.sh $<TARGET_FILE:fovea>
                 ${CMAKE_CURRENT_BINARY_DIR}/scenes ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json
                 ${PROJECT_SOURCE_DIR}/tests/data/scenes/open_box.json)
set_tests_properties(bench_scenes_do_not_share_gpu_meshes PROPERTIES LABELS gpu TIMEOUT 180
                     PASS_REGULAR_EXPRESSION "second scene unchanged")
add_test(NAME bench_stops_cleanly_on_ctrl_c
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_interrupt.sh $<TARGET_FILE:fovea>
                 ${CMAKE_CURRENT_BINARY_DIR}/interrupt ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json)
set_tests_properties(bench_stops_cleanly_on_ctrl_c PROPERTIES LABELS gpu TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "interrupted cleanly, first view kept")
