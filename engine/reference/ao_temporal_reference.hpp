#pragma once
// The temporal accumulation pass (passes/ao_temporal.hpp, shaders/ao_temporal.frag)
// in plain C++ and double precision, for tests, written from the rule in
// ao_temporal.hpp and not from the shader: positions from the reversed-Z
// depth (not the decoded AO input), the projection as a full matrix, the
// nearest texel of the reprojected point, the same rejections and blend.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/reference/gbuffer_view.hpp"

namespace fovea::reference {

// One frame's input, all arrays in GL row order (row 0 at the bottom).
struct AoTemporalReferenceFrame {
  GBufferView gbuffer;
  glm::mat4 projection{1.0f};
  glm::mat4 view{1.0f};          // world → view
  std::span<const double> ao;    // this frame's AO
  std::span<const int> samples;  // n per pixel (≥ 1)
  std::span<const int> rates;    // render pixels per AO sample (1, 2, 4); empty: all 1
};

struct AoTemporalReferenceSettings {
  int cap = 32;  // the cap on the accumulated count (≥ 1)
  double depthTolerance = 0.02;
  double normalCosMin = 0.9;
  // ≥ 1: where n < cap and the kept history holds h ≥ cap − n samples, the
  // frame's AO holds ceil(n / divisor) samples (at least 1), and the blend
  // weights it by that count.
  int frameSampleDivisor = 1;
  // n at or above which a pixel never accumulates nor is reduced (the gaze
  // modes' white spot, N = Nmax); 0: the cap.
  int fullQualitySamples = 0;
};

// Last frame as the reference remembers it; `valid` false: no history
// (first frame, or a camera cut).
struct AoTemporalReferenceState {
  bool valid = false;
  glm::ivec2 size{0};
  glm::dmat4 view{1.0}, projection{1.0};
  std::vector<double> ao, count, viewZ;  // viewZ 0: sky
  std::vector<int> samples, rates;
  std::vector<glm::dvec3> normals;
};

struct AoTemporalReferenceResult {
  std::vector<double> ao;
  std::vector<double> weight;    // history weight w used (0: rejected)
  std::vector<double> count;     // w + used
  std::vector<int> samplesUsed;  // the estimator's count this frame
};

// The estimator's count per pixel this frame (frame.ao is not read) given
// the history in `state`, which is left as it is.
core::Result<std::vector<int>> aoTemporalReferenceFrameSamples(
    const AoTemporalReferenceFrame& frame, const AoTemporalReferenceSettings& s,
    const AoTemporalReferenceState& state);

// Accumulates one frame into `state` and returns its output. Errors on
// malformed input; a size or projection change drops the history.
core::Result<AoTemporalReferenceResult> aoTemporalReference(const AoTemporalReferenceFrame& frame,
                                                            const AoTemporalReferenceSettings& s,
                                                            AoTemporalReferenceState& state);

}  // namespace fovea::reference
