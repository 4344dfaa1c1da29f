# `fovea bench` end to end, at tiny sizes with few frames and rays: the files
# and rows it promises, trace replay, scenes kept apart, Ctrl-C, bad input.
# No timing is asserted.
set(cathedral ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json)

# bench_test(NAME [LABEL l] TIMEOUT seconds EXIT rc PASS regex COMMAND ...):
# passes when COMMAND exits with rc AND a line of its output matches PASS
# (expect.sh: ctest's PASS_REGULAR_EXPRESSION alone would ignore the exit).
function(bench_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LABEL;TIMEOUT;EXIT;PASS" "COMMAND")
  if(NOT arg_LABEL)
    set(arg_LABEL gpu)
  endif()
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh ${arg_EXIT} "${arg_PASS}" ${arg_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS ${arg_LABEL} TIMEOUT ${arg_TIMEOUT})
endfunction()

bench_test(bench_writes_every_file TIMEOUT 120 EXIT 0 PASS "^bench output complete"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_output.sh ${CMAKE_CURRENT_BINARY_DIR}/out
          $<TARGET_FILE:fovea> bench --scene ${cathedral}
          --cameras 0 --res 64x36 --gaze center --frames 2 --warmup 0 --rays 16)
bench_test(bench_rejects_unknown_gaze TIMEOUT 60 EXIT 1
  PASS "--gaze: expected center, corners or trace:FILE"
  COMMAND $<TARGET_FILE:fovea> bench --gaze nowhere --out ${CMAKE_CURRENT_BINARY_DIR}/never)
bench_test(bench_replays_a_gaze_trace TIMEOUT 120 EXIT 0 PASS "^trace replayed at"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_trace.sh $<TARGET_FILE:fovea>
          ${CMAKE_CURRENT_BINARY_DIR}/trace ${cathedral})
bench_test(bench_rejects_a_missing_trace TIMEOUT 60 EXIT 1 PASS "--gaze: .*/nonexistent/walk.csv"
  COMMAND $<TARGET_FILE:fovea> bench --gaze center,trace:/nonexistent/walk.csv
          --out ${CMAKE_CURRENT_BINARY_DIR}/never)
bench_test(bench_scenes_do_not_share_gpu_meshes TIMEOUT 180 EXIT 0 PASS "^second scene unchanged"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_scenes.sh $<TARGET_FILE:fovea>
          ${CMAKE_CURRENT_BINARY_DIR}/scenes ${cathedral}
          ${PROJECT_SOURCE_DIR}/tests/data/scenes/open_box.json)
bench_test(bench_stops_cleanly_on_ctrl_c TIMEOUT 120 EXIT 0
  PASS "^interrupted cleanly, first view kept"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_interrupt.sh $<TARGET_FILE:fovea>
          ${CMAKE_CURRENT_BINARY_DIR}/interrupt ${cathedral})
