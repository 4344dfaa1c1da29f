fovea_add_gtest(game_tests LABEL unit SOURCES
  camera_director_test.cpp
  collision_mesh_test.cpp
  contact_sheet_test.cpp
  dwell_objective_test.cpp
  flicker_report_test.cpp
  input_script_test.cpp
  pooled_percentile_test.cpp
  screen_cover_test.cpp
  soak_report_test.cpp
  soak_schedule_test.cpp
  tour_report_test.cpp
  walk_options_test.cpp
  walker_test.cpp
  LIBS fovea_game)
