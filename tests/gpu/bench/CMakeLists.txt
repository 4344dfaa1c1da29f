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
                     PASS_REGULAR_EXPRESSION "--gaze: expected center or corners")
