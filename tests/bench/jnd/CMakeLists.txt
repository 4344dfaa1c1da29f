# jnd_cost: the JND metric's cost per step at 1280x720 and 1920x1080. Not a
# ctest test (timings are not asserted); the smoke run below only checks it
# runs.
add_executable(jnd_cost jnd_cost.cpp)
target_link_libraries(jnd_cost PRIVATE fovea::engine fovea::reference fovea_warnings)
add_test(NAME jnd_cost_smoke COMMAND jnd_cost --size=64x36 --repeats=1)
set_tests_properties(jnd_cost_smoke PROPERTIES LABELS unit)
