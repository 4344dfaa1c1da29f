# tools/plot_bench.py's verdicts on the JND (equal time, equal quality) on a
# hand-made results.json whose answers the test works out by hand. Debian's
# python3, as the bench runs the script; no matplotlib needed.
add_test(NAME plot_bench_summary
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_bench_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(plot_bench_summary PROPERTIES LABELS unit TIMEOUT 60)
