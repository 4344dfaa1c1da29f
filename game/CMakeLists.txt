# fovea-walk: the walkthrough game (window) and its headless tour. The game's
# logic lives in fovea_game so the unit tests link it without a main().
add_library(fovea_game STATIC
  camera_director.cpp
  cathedral_props.cpp
  collision_mesh.cpp
  contact_sheet.cpp
  dwell_objective.cpp
  flicker_meter.cpp
  flicker_report.cpp
  flicker_tour.cpp
  frame_renderer.cpp
  gaze_input.cpp
  hud.cpp
  headless_tour.cpp
  input_script.cpp
  player_start.cpp
  pooled_percentile.cpp
  screen_cover.cpp
  resident_memory.cpp
  screenshot.cpp
  soak_report.cpp
  soak_run.cpp
  soak_schedule.cpp
  tour_report.cpp
  tour_stage.cpp
  tracker_process.cpp
  walk_input.cpp
  walk_options.cpp
  walk_scene.cpp
  walk_toggles.cpp
  walk_views.cpp
  walker.cpp
  windowed_game.cpp)
target_include_directories(fovea_game PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fovea_game PUBLIC fovea::engine fovea::reference glfw
                                 PRIVATE PkgConfig::IMGUI CLI11::CLI11 fovea_warnings)

add_executable(fovea-walk main.cpp)
target_link_libraries(fovea-walk PRIVATE fovea_game fovea_warnings)
