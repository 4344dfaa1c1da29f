# The command lines of `fovea` and `fovea-walk` (CLI11): --help on every
# subcommand, and what a bad command line answers. No GL context is made.
fovea_add_gtest(option_text_tests LABEL unit
  SOURCES option_text_test.cpp ${PROJECT_SOURCE_DIR}/tools/option_text.cpp)

set(help ${CMAKE_CURRENT_SOURCE_DIR}/expect_help.sh)
set(failure ${PROJECT_SOURCE_DIR}/tests/gpu/cli/expect_failure.sh)
set(fovea $<TARGET_FILE:fovea>)
set(walk $<TARGET_FILE:fovea-walk>)

# cli_help_NAME: `PROGRAM ARGS... --help` exits 0 and lists each WORD.
function(cli_help name)
  add_test(NAME cli_help_${name} COMMAND ${help} ${ARGN})
  set_tests_properties(cli_help_${name} PROPERTIES LABELS unit TIMEOUT 30)
endfunction()

cli_help(fovea ${fovea} -- aoref bake bench box cathedral compare demo-frame fake-tracker foveation gaze
  render shaders version)
cli_help(aoref ${fovea} aoref -- "Usage: fovea aoref" --scene --out --res --rays --radius --seed
  --threads --camera --eye --look-at --fov --build-dir)
cli_help(bake ${fovea} bake -- "Usage: fovea bake" input --out --target-triangles --up --scale)
cli_help(bench ${fovea} bench -- "Usage: fovea bench" --scene --cameras --res --gaze --frames
  --warmup --rays --out --no-plots --timing-only --build-dir)
cli_help(box ${fovea} box -- "Usage: fovea box" --out --width --height --depth)
cli_help(cathedral ${fovea} cathedral -- "Usage: fovea cathedral" --out --seed --detail)
cli_help(demo_frame ${fovea} demo-frame -- "Usage: fovea demo-frame" --out --size --exposure
  --graph)
cli_help(fake_tracker ${fovea} fake-tracker -- "Usage: fovea fake-tracker" --protocol --port
  --seconds --rate --seed)
cli_help(foveation ${fovea} foveation -- "Usage: fovea foveation" --display --gaze --scale --nmin
  --nmax --native)
cli_help(gaze ${fovea} gaze -- "Usage: fovea gaze" --device --seconds --width --height --display
  --rate --record --one-euro)
cli_help(render ${fovea} render -- "Usage: fovea render" --scene --out --res --width --height --ao
  --ao-estimator hemisphere|gtao --ao-radius --ao-intensity --gaze --display --scale --nmin --nmax
  --view --show-gaze --samples --ao-all-terms --exposure
  --warmup --frames --graph --camera --eye --look-at --fov --build-dir)
cli_help(shaders ${fovea} shaders -- "Usage: fovea shaders" --list --emit --root --map-log
  --sources)
cli_help(version ${fovea} version -- "Usage: fovea version")
cli_help(walk ${walk} -- "Usage: fovea-walk" --scene --gaze --camera --ao --ao-estimator
  hemisphere|gtao --ao-radius --ao-intensity --width --height
  --fullscreen --no-vsync --frames --script --out --build-dir --headless --every --soak
  --soak-baseline --tracker-every --tracker-exe)

# cli_refuses_NAME: the command fails (no crash) with a message matching REGEX.
function(cli_refuses name regex)
  add_test(NAME cli_refuses_${name} COMMAND ${failure} ${regex} ${ARGN})
  set_tests_properties(cli_refuses_${name} PROPERTIES LABELS unit TIMEOUT 30)
endfunction()

cli_refuses(unknown_option "fovea render: unknown option --bogus \\(see `fovea render --help`"
  ${fovea} render --scene s.json --out x.png --bogus 1)
cli_refuses(unknown_options "unknown option --one, --two" ${fovea} version --one --two)
cli_refuses(stray_argument "fovea cathedral: unexpected argument \"stray\""
  ${fovea} cathedral --out x.glb stray)
cli_refuses(missing_value "fovea render: --scene: 1 required .* missing" ${fovea} render --scene)
cli_refuses(required_option "fovea render: --scene is required" ${fovea} render --out x.png)
cli_refuses(bad_whole_number
  "fovea render: --frames: expected a whole number from 1 to 1000, found \"2.5\""
  ${fovea} render --scene s.json --out x.png --frames 2.5)
cli_refuses(bad_number "fovea fake-tracker: --rate: expected a number from 1 to 2000, found \"0.5\""
  ${fovea} fake-tracker --rate 0.5)
cli_refuses(bad_choice "fovea render: --view: expected final, ao, .* or history, found \"nope\""
  ${fovea} render --scene s.json --out x.png --view nope)
# The multi-rate mode's options: each refused where it has no meaning.
cli_refuses(bad_ao_rate "fovea render: --ao-rate: expected 1, 2 or 4, found \"3\""
  ${fovea} render --scene s.json --out x.png --ao-rate 3)
cli_refuses(rate_view_needs_rate_grids
  "fovea render: --view rate shows the AO's rate tiles: it needs --ao multirate or --ao-rate 2|4"
  ${fovea} render --scene s.json --out x.png --view rate)
cli_refuses(history_view_needs_temporal
  "fovea render: --view history shows the temporal accumulation's weight: it needs --ao-temporal"
  ${fovea} render --scene s.json --out x.png --view history)
cli_refuses(history_samples_need_temporal
  "fovea render: --ao-history-samples and --ao-frame-divisor set the temporal accumulation: they need --ao-temporal"
  ${fovea} render --scene s.json --out x.png --ao-history-samples 16)
cli_refuses(no_raw_view_on_rate_grids
  "fovea render: --view ao-raw: with --ao multirate at rate 1 the raw AO exists only on the rate grids"
  ${fovea} render --scene s.json --out x.png --ao multirate --view ao-raw)
cli_refuses(bad_camera_list "fovea bench: --cameras: expected all or camera indices"
  ${fovea} bench --cameras one)
cli_refuses(walk_unknown_option "fovea-walk: .*not expected: --bogus" ${walk} --bogus)
cli_refuses(walk_bad_width "fovea-walk: --width: Value 10 not in range 16 to 8192" ${walk} --width 10)
cli_refuses(walk_bad_ao "fovea-walk: --ao: expected off, full, gaze or multirate, found \"x\"" ${walk} --ao x)
cli_refuses(walk_soak_bad_frames "fovea-walk: --frames: the soak needs a multiple of 250 above --soak-baseline 1000, found 1100"
  ${walk} --soak --out /tmp --frames 1100)

# The AO choice: one reader per value (engine/ao/ao_choice.hpp) behind both
# programs' options and the scene file's "ao".
cli_refuses(bad_ao_estimator
  "fovea render: --ao-estimator: expected hemisphere or gtao, found \"hbao\""
  ${fovea} render --scene s.json --out x.png --ao-estimator hbao)
cli_refuses(bad_ao_radius
  "fovea render: --ao-radius: expected a positive finite radius in metres, found \"-1\""
  ${fovea} render --scene s.json --out x.png --ao-radius -1)
cli_refuses(nan_ao_radius "fovea render: --ao-radius: expected a positive finite .* found \"nan\""
  ${fovea} render --scene s.json --out x.png --ao-radius nan)
cli_refuses(bad_ao_intensity
  "fovea render: --ao-intensity: expected a finite exponent >= 0 \\(1: the AO as estimated, 0: no AO\\), found \"-2\""
  ${fovea} render --scene s.json --out x.png --ao-intensity -2)
cli_refuses(walk_bad_ao_estimator
  "fovea-walk: --ao-estimator: expected hemisphere or gtao, found \"x\"" ${walk} --ao-estimator x)
cli_refuses(walk_bad_ao_radius "fovea-walk: --ao-radius: expected a positive finite radius"
  ${walk} --ao-radius 0)
cli_refuses(walk_bad_ao_intensity "fovea-walk: --ao-intensity: expected a finite exponent"
  ${walk} --ao-intensity inf)

# The progress of long runs (tools/bench/progress): redrawn in place on a
# terminal (a real pty), one line per phase in a file or a pipe.
fovea_add_gtest(progress_tests LABEL unit
  SOURCES progress_test.cpp ${PROJECT_SOURCE_DIR}/tools/bench/progress.cpp LIBS util)

# The bench's still-camera sequence (--gaze observer[:SEED]) against the
# synthetic observer's ground truth.
fovea_add_gtest(bench_observer_tests LABEL unit
  SOURCES bench_observer_test.cpp ${PROJECT_SOURCE_DIR}/tools/bench/bench_gazes.cpp
          ${PROJECT_SOURCE_DIR}/tools/option_text.cpp
  LIBS fovea::engine)

# `fovea compare` (tools/commands/compare.cpp): help, refusals that need no
# image, and a real comparison on the oracle's images (skipped without them).
cli_help(compare ${fovea} compare -- "Usage: fovea compare" test reference --gaze --display --peak
  --contrast --map --json)
cli_refuses(compare_unreadable "fovea compare: the test image missing.png: cannot read"
  ${fovea} compare missing.png missing.png --gaze 1,1)
cli_refuses(compare_nan_gaze "fovea compare: --gaze: expected X,Y in image pixels .* found \"nan,3\""
  ${fovea} compare a.png b.png --gaze nan,3)
cli_refuses(compare_needs_gaze "fovea compare: --gaze is required" ${fovea} compare a.png b.png)
add_test(NAME cli_compare_oracle
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_test.py ${fovea} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_compare_oracle PROPERTIES LABELS unit TIMEOUT 60 SKIP_RETURN_CODE 77)
