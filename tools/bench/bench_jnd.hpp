#pragma once
// The perceptual columns of one view (docs/bench.md "JND"): every method's
// AO applied to the view's lit frame, shown on the default display
// (reference::DisplayModel) and compared in JND (reference/jnd.hpp) with the
// same frame under each reference AO, at every gaze the method is measured
// at; and, against the 512-sample SSAO only, at both ends of the paper's k
// and for the AO alone.
//
// What does not depend on the gaze is done once: each reference's local
// means once per view, each (image, reference) pair's band contrasts once
// (a full-frame method's serve every gaze), each viewer once per (gaze, k).
// One pair's contrasts (seven float images) live only while its viewers are
// evaluated; the variants keep the small statistics.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/foveation/display_geometry.hpp"
#include "engine/reference/displayed_luminance.hpp"
#include "tools/bench/bench_gazes.hpp"
#include "tools/bench/bench_report.hpp"
#include "tools/bench/bench_variants.hpp"

namespace fovea::tools::bench {

// Fills every variant's `jnd`. Writes, for GD-SSAO s = 1 (Nmax 32) of each
// estimator at each gaze, its JND maps against full-32 and the 512-sample SSAO to
// `imageDir`/<viewTag>_<gaze>_<label>_jnd_<ref>.png (label gaze-s1 or gtao-gaze-s1). What cannot be
// measured is left NaN, with a message on stderr.
void measureJnd(std::vector<Variant>& variants, const References& refs,
                const reference::LitParts& lit, const foveation::DisplayGeometry& display,
                const std::vector<BenchGaze>& gazes, const std::filesystem::path& imageDir,
                const std::string& viewTag);

}  // namespace fovea::tools::bench
