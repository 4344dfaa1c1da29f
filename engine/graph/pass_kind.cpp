#include "engine/graph/pass_kind.hpp"

#include <algorithm>

namespace fovea::graph {

const char* passKindName(PassKind kind) {
  switch (kind) {
    case PassKind::other: return "other";
    case PassKind::gbuffer: return "gbuffer";
    case PassKind::lightCulling: return "light culling";
    case PassKind::lighting: return "lighting";
    case PassKind::composite: return "composite";
    case PassKind::exposure: return "exposure";
    case PassKind::present: return "present";
    case PassKind::debugView: return "debug view";
    case PassKind::aoRateTiles: return "ao rate tiles";
    case PassKind::aoInput: return "ao input";
    case PassKind::aoReproject: return "ao reproject";
    case PassKind::aoEstimator: return "ao estimator";
    case PassKind::aoBlur: return "ao blur";
    case PassKind::aoUpsample: return "ao upsample";
    case PassKind::aoTemporal: return "ao temporal";
  }
  return "?";
}

bool isAoChainKind(PassKind kind) {
  return kind >= PassKind::aoRateTiles && kind <= PassKind::aoTemporal;
}

std::optional<double> passKindMs(const gpu::FrameTimings& timings,
                                 std::initializer_list<PassKind> kinds) {
  std::optional<double> sum;
  for (const gpu::PassTiming& pass : timings.passes)
    if (std::find(kinds.begin(), kinds.end(), passKindOf(pass)) != kinds.end())
      sum = sum.value_or(0.0) + pass.milliseconds;
  return sum;
}

std::optional<double> aoChainKindsMs(const gpu::FrameTimings& timings) {
  std::optional<double> sum;
  for (const gpu::PassTiming& pass : timings.passes)
    if (isAoChainKind(passKindOf(pass))) sum = sum.value_or(0.0) + pass.milliseconds;
  return sum;
}

}  // namespace fovea::graph
