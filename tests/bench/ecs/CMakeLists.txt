# ecs_bench: a view over two components against the same update over plain
# arrays, measured in one run; prints both and their ratio. Not a ctest test
# (timings are not asserted); the smoke run below only checks it runs.
add_executable(ecs_bench ecs_view_bench.cpp)
target_link_libraries(ecs_bench PRIVATE fovea::engine fovea_warnings benchmark::benchmark)
add_test(NAME ecs_bench_smoke
         COMMAND ecs_bench --entities=1000 --benchmark_min_time=0.001)
set_tests_properties(ecs_bench_smoke PROPERTIES LABELS unit)
