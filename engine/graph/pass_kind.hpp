#pragma once
// What a render-graph pass is, as a tag given to addPass. Figures that add
// passes up (the AO chain's time, the estimator's, the bench's columns) sum
// by kind, never by name: names are for people (debug groups, dumps) and may
// change, and a pass whose name no longer matches a list would silently
// leave the sum.
#include <cstdint>
#include <initializer_list>
#include <optional>

#include "engine/gpu/timer.hpp"

namespace fovea::graph {

enum class PassKind : std::uint32_t {
  other,         // untagged (tests, examples)
  gbuffer,       // the G-buffer: rasterised, or converted from a host's textures
  lightCulling,  // per-tile light lists
  lighting,      // deferred lighting
  composite,     // AO applied to the lit frame, tone mapping
  exposure,      // automatic exposure
  present,       // to the window or a read-back target
  debugView,     // a view for people: sample maps, overlays, labels
  // The AO chain (passes/gd_ssao.hpp), in the order a frame runs it.
  aoRateTiles,  // multi-rate AO's tile codes and lists
  aoInput,      // the decoded AO input (view normal and z)
  aoReproject,  // temporal accumulation's history count, before the estimator
  aoEstimator,  // SSAO or GTAO, at the render size or one rate grid
  aoBlur,       // the bilateral blur, at the render size or one rate grid
  aoUpsample,   // multi-rate AO's upsampling to the render size
  aoTemporal,   // temporal accumulation's blend
};

const char* passKindName(PassKind kind);
bool isAoChainKind(PassKind kind);  // aoRateTiles ... aoTemporal

// The summed time of the frame's passes of these kinds; none when the frame
// ran no pass of them.
std::optional<double> passKindMs(const gpu::FrameTimings& timings,
                                 std::initializer_list<PassKind> kinds);
// Of every pass kind isAoChainKind accepts.
std::optional<double> aoChainKindsMs(const gpu::FrameTimings& timings);

inline PassKind passKindOf(const gpu::PassTiming& timing) {
  return static_cast<PassKind>(timing.kind);
}
inline std::uint32_t passKindTag(PassKind kind) { return static_cast<std::uint32_t>(kind); }

}  // namespace fovea::graph
