# `fovea bench` end to end, at tiny sizes with few frames and rays: the files
# and rows it promises, the values that follow from the methods
# (check_bench_values.py), trace replay, scenes kept apart, Ctrl-C, bad input.
# No timing is asserted.
set(cathedral ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json)
set(values ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_values.py)
set(data ${PROJECT_SOURCE_DIR}/tests/data/bench)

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
# The values that follow from the methods (check_bench_values.py), at the
# centre and the four corners. 320x180, not 64x36: on the paper's display
# N(E) < Nmax needs fc(E) below half the pixels per degree, and at a corner
# gaze that first happens at about 300·s pixels across (docs/bench.md), so a
# smaller run foveates nothing; at 320x180 s = 1 foveates from a corner
# (checked), s = 1.5 and 2 do not yet (640x360 would, at 4x the time). One
# frame and 4 rays: the checks need no timing and no ray-traced AO. Both
# estimators (the default), each checked against its own full-frame rows.
bench_test(bench_values_hold TIMEOUT 300 EXIT 0
  PASS "^bench values hold: [0-9]+ rows, 5 configurations, estimators hemisphere, gtao$"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_values.sh ${CMAKE_CURRENT_BINARY_DIR}/values
          $<TARGET_FILE:fovea> bench --scene ${cathedral} --cameras 0 --res 320x180
          --gaze center,corners --frames 1 --warmup 0 --rays 4 --no-plots)
# --timing-only at 320x180 (as gpu_check.sh runs it, smaller): the times and
# ratios only, every row timed on the frames after the warm-up, both
# estimators' rows; then GTAO alone (--estimators gtao, which only a timing
# run may ask for).
bench_test(bench_timing_only TIMEOUT 180 EXIT 0 PASS "^timing-only output complete"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_timing.sh ${CMAKE_CURRENT_BINARY_DIR}/timing 1 2
          $<TARGET_FILE:fovea> bench --scene ${cathedral} --cameras 0 --res 320x180
          --gaze center --build-dir ${CMAKE_BINARY_DIR})
bench_test(bench_timing_only_one_estimator TIMEOUT 120 EXIT 0 PASS "^timing-only output complete"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_timing.sh ${CMAKE_CURRENT_BINARY_DIR}/timing-gtao 0 1
          $<TARGET_FILE:fovea> bench --scene ${cathedral} --cameras 0 --res 64x36
          --gaze center --estimators gtao --build-dir ${CMAKE_BINARY_DIR})
bench_test(bench_rejects_gtao_alone_with_references TIMEOUT 60 EXIT 1
  PASS "--estimators: a run with references needs hemisphere"
  COMMAND $<TARGET_FILE:fovea> bench --estimators gtao --out ${CMAKE_CURRENT_BINARY_DIR}/never)
bench_test(bench_rejects_unknown_estimator TIMEOUT 60 EXIT 1
  PASS "--estimators: expected estimators among hemisphere,gtao, found \"ssdo\""
  COMMAND $<TARGET_FILE:fovea> bench --estimators hemisphere,ssdo
          --out ${CMAKE_CURRENT_BINARY_DIR}/never)
bench_test(bench_rejects_unknown_gaze TIMEOUT 60 EXIT 1
  PASS "--gaze: expected center, corners, trace:FILE or observer\\[:SEED\\]"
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

# check_bench_values.py on hand-made rows (tests/data/bench/*.csv, no GPU):
# it passes good ones and names each deliberate break.
function(bench_values name rc pass csv)
  bench_test(bench_values_${name} LABEL unit TIMEOUT 30 EXIT ${rc} PASS "${pass}"
    COMMAND /usr/bin/python3 ${values} ${data}/${csv})
endfunction()
bench_values(pass_without_jnd 0
  "^skipped: no column full32_jnd_p99 in the CSV" values_ok.csv)
bench_values(pass_with_jnd_and_nmax_rows 0
  "^checked 4 JND column\\(s\\): finite and >= 0" values_ok_jnd.csv)
bench_values(catch_whitespot 1
  "^FAIL: cathedral cam 0 640x360 corner-tl gaze-s1.5: whitespot_raw_rmse_vs_full32 = 0.001, expected exactly 0"
  broken_whitespot.csv)
bench_values(catch_empty_whitespot 1
  "^FAIL: cathedral cam 0 640x360 corner-tl gaze-s1: whitespot_pixels = 0, expected 1 to 230400"
  broken_whitespot_empty.csv)
bench_values(catch_whole_screen_whitespot_at_a_corner 1
  "^FAIL: cathedral cam 0 640x360 corner-tl gaze-s1: whitespot_pixels = 230400, the whole screen"
  broken_whitespot_whole.csv)
bench_values(pass_beyond_the_paper 0
  "^checked the rows beyond the paper: full-temporal, gaze-temporal, half, half-temporal, multirate, multirate-temporal$"
  values_ok_beyond.csv)
bench_values(catch_half_mean 1
  "^FAIL: cathedral cam 0 320x180 corner-tl half-8: mean_samples = 2, expected n = 8$"
  broken_beyond_half_mean.csv)
bench_values(catch_missing_multirate_row 1
  "^FAIL: cathedral cam 0 320x180 center: multirate rows .*expected none or"
  broken_beyond_multirate_rows.csv)
bench_values(catch_multirate_at_nmax_in_a_corner 1
  "^FAIL: cathedral cam 0 320x180 corner-tl multirate-s1: mean_samples = 32.0 at a corner gaze"
  broken_beyond_multirate_corner.csv)
bench_test(bench_values_require_every_family_beyond_the_paper LABEL unit TIMEOUT 30 EXIT 1
  PASS "^FAIL: no rows of full-temporal, gaze-temporal, half, half-temporal, multirate, multirate-temporal"
  COMMAND /usr/bin/python3 ${values} --require-beyond ${data}/values_ok.csv)
bench_values(catch_full32_rmse 1
  "^FAIL: cathedral cam 0 640x360 center full-32: full32_rmse = 1e-07, expected exactly 0"
  broken_full32_rmse.csv)
bench_values(catch_corner_at_nmax 1
  "^FAIL: cathedral cam 0 640x360 corner-tl gaze-s1: mean_samples = 32.0 at a corner gaze, expected < Nmax = 32"
  broken_corner_mean.csv)
bench_values(catch_centre_above_nmax 1
  "^FAIL: cathedral cam 0 640x360 center gaze-s1: mean_samples = 32.5, expected <= Nmax = 32"
  broken_centre_mean.csv)
bench_values(catch_full_mean 1
  "^FAIL: cathedral cam 0 640x360 center full-8: mean_samples = 7.9, expected n = 8"
  broken_full_mean.csv)
bench_values(catch_missing_count 1
  "^FAIL: cathedral cam 0 640x360 center: full-frame n = \\[2, 4, 8, 16, 24, 32, 64\\], expected"
  broken_full_counts.csv)
bench_values(catch_missing_variant 1
  "^FAIL: cathedral cam 0 640x360 corner-tl: GD-SSAO rows \\['gaze-s1', 'gaze-s1-n12', 'gaze-s1-n16', 'gaze-s1-n24', 'gaze-s1.5', 'gaze-s2'\\]"
  broken_nmax_rows.csv)
bench_values(catch_jnd_full32 1
  "^FAIL: cathedral cam 0 640x360 corner-tl full-32: full32_jnd_pooled = 0.02, expected exactly 0"
  broken_jnd_full32.csv)
bench_values(catch_jnd_nan 1
  "^FAIL: cathedral cam 0 640x360 center gaze-s1-n8: ssao512_jnd_p99 = nan, expected finite and >= 0"
  broken_jnd_nan.csv)
bench_values(pass_with_both_estimators 0
  "^bench values hold: 60 rows, 2 configurations, estimators hemisphere, gtao$"
  values_ok_estimators.csv)
bench_values(catch_gtao_whitespot 1
  "^FAIL: cathedral cam 0 640x360 corner-tl gtao-gaze-s1: whitespot_raw_rmse_vs_full32 = 0.002, expected exactly 0"
  broken_gtao_whitespot.csv)
bench_values(catch_missing_gtao_count 1
  "^FAIL: cathedral cam 0 640x360 center gtao: full-frame n = \\[2, 4, 8, 16, 24, 32, 64\\], expected"
  broken_gtao_full_counts.csv)
bench_values(catch_no_corner 1
  "^FAIL: gazes \\['center'\\]: the checks need a centre and a corner gaze" broken_no_corner.csv)

# kill -9 at random moments (seeded, printed) of a tiny two-view bench and of
# a gaze recording: every file left is the previous whole version or a new
# whole one, and a run to the end removes the temporaries the kills left
# (check_kill_leaves_whole_files.py). FOVEA_KILL_SEED=N replays another seed.
set(kill_check ${CMAKE_CURRENT_SOURCE_DIR}/check_kill_leaves_whole_files.py)
bench_test(bench_kill_leaves_whole_files TIMEOUT 600 EXIT 0 PASS "^kills left whole files: "
  COMMAND /usr/bin/python3 ${kill_check} bench $<TARGET_FILE:fovea>
          ${CMAKE_CURRENT_BINARY_DIR}/kill-bench 18 20 --
          bench --scene ${cathedral} --cameras 0 --res 16x16,24x16 --gaze center --frames 1
          --warmup 0 --rays 1 --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/kill-bench)
bench_test(gaze_record_kill_leaves_whole_files LABEL unit TIMEOUT 300 EXIT 0
  PASS "^kills left whole files: "
  COMMAND /usr/bin/python3 ${kill_check} gaze $<TARGET_FILE:fovea>
          ${CMAKE_CURRENT_BINARY_DIR}/kill-gaze 18 20 --
          gaze --device synthetic --rate 20000 --seconds 0.5
          --record ${CMAKE_CURRENT_BINARY_DIR}/kill-gaze/trace.csv)
