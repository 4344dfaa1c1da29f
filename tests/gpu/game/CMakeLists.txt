# fovea-walk in a real window under Xvfb with scripted input: walking,
# switching cameras, a minimised (0 x 0) stretch, AO modes, screenshots.
# The test binary runs fovea-walk itself, then checks the screenshots.
add_executable(game_window_tests game_window_test.cpp)
target_link_libraries(game_window_tests PRIVATE fovea::engine fovea::image fovea_warnings GTest::gtest
                                                GTest::gtest_main)
target_include_directories(game_window_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(game_window_tests PRIVATE
  FOVEA_WALK_EXE="$<TARGET_FILE:fovea-walk>"
  FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOVEA_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(game_window_tests fovea-walk)
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME fovea_walk_under_xvfb
         COMMAND ${XVFB_RUN} --auto-servernum --server-args=-screen\ 0\ 640x480x24
                 $<TARGET_FILE:game_window_tests> --gtest_filter=FoveaWalk.*)
set_tests_properties(fovea_walk_under_xvfb PROPERTIES LABELS "gpu;window" TIMEOUT 180
                     RESOURCE_LOCK xvfb)  # one virtual X server at a time (tests/gpu/window)

# The HUD's area in a 960x540 window (docs/game.md "HUD"): compact by default
# and at most a quarter of the window, measured from ImGui's window rectangles
# and from the pixels it changed; F1 opens every section and closes them again.
add_test(NAME fovea_walk_hud_area_under_xvfb
         COMMAND ${XVFB_RUN} --auto-servernum --server-args=-screen\ 0\ 1280x720x24
                 $<TARGET_FILE:game_window_tests> --gtest_filter=FoveaWalkHud.*)
set_tests_properties(fovea_walk_hud_area_under_xvfb PROPERTIES LABELS "gpu;window" TIMEOUT 180
                     RESOURCE_LOCK xvfb)

# The headless tour through EGL: 4 frames of the "tour" path at 96x54, the
# CSV, the summary with its gaze / full ratios, and the contact sheet of the
# sampled frames 0, 2, 3: three rows of three 96x54 tiles with 8 px gaps,
# 3 * (96 + 8) + 8 = 320 by 3 * (54 + 8) + 8 = 194 (its layout is unit-tested).
add_test(NAME fovea_walk_headless_tour
         COMMAND fovea-walk --headless --camera tour --gaze synthetic --frames 4 --width 96
                 --height 54 --every 2 --out ${CMAKE_CURRENT_BINARY_DIR}/headless_tour
                 --scene ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json
                 --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(fovea_walk_headless_tour PROPERTIES LABELS gpu TIMEOUT 120
  PASS_REGULAR_EXPRESSION "times: median of frames 1.+3 of frames.csv, after 1 warm-up frame.*AO pass: +full [0-9.]+ ms, gaze [0-9.]+ ms, ratio gaze/full [0-9.]+.*wrote 6 PNG frames.*contact sheet: [^ ]*/contact_sheet.png \\(320x194; rows: frames 0, 2, 3;")

# The soak run, short (docs/game.md "The soak run"; tools/soak.sh runs the
# 10,000 frames): 500 frames at 160x90, every AO cell and camera path in the
# first 216, the loopback fake tracker killed every 100 frames and started
# again 30 later; the live GL textures, buffers, framebuffers and programs
# after frame 250 and after frame 500 must be the same, and the resident
# memory may grow by at most 2 MB between them. fovea-walk's exit code
# decides (1 on FAIL). glibc's mmap threshold is pinned here: by default it
# rises after the first large frees, so blocks that the first cycle took
# from mmap (and gave back) come from the heap in the second, which keeps
# its high-water mark; measured, +7.9 MB from frame 250 to 500 by default,
# flat from then on (the 10,000-frame run's baseline is frame 1,000), and
# -0.01 MB with the threshold pinned. It changes where memory comes from,
# not what is kept: a leaked 256 KB every 25 frames still fails the check.
add_test(NAME fovea_walk_soak_short
         COMMAND fovea-walk --soak --frames 500 --soak-baseline 250 --tracker-every 100
                 --display 2.5,1.40625,65 --tracker-exe $<TARGET_FILE:fovea>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/soak_short
                 --scene ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json
                 --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(fovea_walk_soak_short PROPERTIES LABELS gpu TIMEOUT 300
                     ENVIRONMENT MALLOC_MMAP_THRESHOLD_=131072)

# The still-camera flicker tour (docs/game.md): 8 frames at 128x72 with full-32
# and GD-SSAO at s = 1, 1.5, 2. Full-32 must not flicker at all, GD-SSAO's
# JND figures must be finite and ≥ 0, and GD-SSAO at s = 1 must flicker in
# some frame but below 1 JND in every one; the script's exit code decides
# (no PASS_REGULAR_EXPRESSION, which would ignore it). On the paper's display
# every pixel of a 128x72 frame is inside the white spot, so the display
# here is 2 x 1.125 cm at 65 cm: pixels of 1/73 degree (f_d = 36 cpd, as a
# 1280x720 frame on a 20-cm-wide panel; `fovea foveation --display
# 20,11.25,65`), a white spot of 0.58 degrees (42 px) at s = 1 in a frame of
# ±0.88 x ±0.49 degrees, so s = 1 has a periphery (s = 1.5 and 2, measured,
# still cover the frame).
add_test(NAME fovea_walk_flicker_still_camera
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_flicker.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/flicker 8
                 $<TARGET_FILE:fovea-walk> --headless --still --flicker --camera tour
                 --gaze synthetic --width 128 --height 72 --every 4 --display 2,1.125,65
                 --scene ${PROJECT_SOURCE_DIR}/assets/scenes/cathedral.json
                 --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(fovea_walk_flicker_still_camera PROPERTIES LABELS gpu TIMEOUT 120)

# The game's frame over every debug view × gaze state × AO cell, headless
# (issue "fovea-walk quits when the ROI view meets a full-quality frame").
fovea_add_gtest(walk_views_gpu_tests LABEL gpu SOURCES walk_views_matrix_test.cpp LIBS fovea_game)
target_compile_definitions(walk_views_gpu_tests PRIVATE FOVEA_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(walk_views_gpu_tests fovea_assets_generated)

# fovea-walk's debug views in a window under Xvfb with a loopback Open Gaze
# tracker that the test kills mid-run, and with one that is not there.
add_executable(views_window_tests views_window_test.cpp)
target_link_libraries(views_window_tests PRIVATE fovea::engine fovea::image fovea_warnings
                                                 GTest::gtest GTest::gtest_main)
target_include_directories(views_window_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(views_window_tests PRIVATE
  FOVEA_WALK_EXE="$<TARGET_FILE:fovea-walk>"
  FOVEA_EXE="$<TARGET_FILE:fovea>"
  FOVEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOVEA_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(views_window_tests fovea-walk fovea)
add_test(NAME fovea_walk_views_under_xvfb
         COMMAND ${XVFB_RUN} --auto-servernum --server-args=-screen\ 0\ 640x480x24
                 $<TARGET_FILE:views_window_tests>)
set_tests_properties(fovea_walk_views_under_xvfb PROPERTIES LABELS "gpu;window" TIMEOUT 300
                     RESOURCE_LOCK xvfb)
