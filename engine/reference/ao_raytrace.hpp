#pragma once
// Ray-traced ambient occlusion, the ground truth SSAO approximates
// (docs/metrics.md): for each surface point, R cosine-weighted rays in the
// hemisphere about its normal, each tested for any hit within the SSAO
// radius against the scene's triangles (Embree 3). AO = the unoccluded
// fraction, 1 = open, as SSAO reports it.
//
// Deterministic for a seed: pixel i uses a Hammersley set of R points
// rotated (Cranley–Patterson) by a hash of (seed, i), independent of the
// thread that runs it. Embree stays inside engine/reference.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/reference/gbuffer_view.hpp"

namespace fovea::reference {

// An Embree device and scene of one triangle mesh; move-only.
class RayScene {
 public:
  // positions: any space (the caller's points must be in the same one);
  // indices: triangle list. Fails on an empty or malformed mesh or when
  // Embree cannot start.
  static core::Result<RayScene> build(std::span<const glm::vec3> positions,
                                      std::span<const std::uint32_t> indices);
  RayScene(RayScene&&) noexcept;
  RayScene& operator=(RayScene&&) noexcept;
  ~RayScene();

  std::size_t triangleCount() const;
  // True when the segment from `origin` along unit `direction` up to
  // `maxDistance` hits any triangle.
  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float maxDistance) const;

 private:
  struct State;
  explicit RayScene(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

struct AoRaytraceSettings {
  double radiusM = 0.5;
  int raysPerPixel = 256;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: one per hardware thread
  // Rays start this far along the normal, relative to the point's distance
  // from the origin (plus 1e-5 m), so that the surface a depth-reconstructed
  // point lies on does not occlude its own rays.
  double relativeOffset = 1e-4;
};

// Called from the calling thread about 5 times a second with finished and
// total points; returning false stops the work (the result is then an error).
using AoProgress = std::function<bool(std::size_t done, std::size_t total)>;

// The rays of point `index` (shared by raytraceAo and heightfieldAo, so both
// cast exactly the same rays): a Hammersley set of raysPerPixel points
// rotated (Cranley–Patterson) by a SplitMix64 hash of (seed, index), mapped
// to the disk and lifted to the hemisphere about unit `normal` (Malley):
// cosine-weighted directions.
class AoRayDirections {
 public:
  AoRayDirections(const glm::dvec3& normal, std::size_t index, const AoRaytraceSettings& settings);
  int count() const { return count_; }
  // Direction i < count(), unit length.
  glm::dvec3 operator()(int i) const;

 private:
  glm::dvec3 n_, t_, b_;
  double shift1_, shift2_;
  int count_;
};

// Where the rays of a point p with unit normal n start: p + n·(relativeOffset·|p| + 1e-5 m).
glm::dvec3 aoRayOrigin(const glm::dvec3& p, const glm::dvec3& n,
                       const AoRaytraceSettings& settings);

// perPoint(i) for i in [0, count) on settings.threads threads, in chunks
// taken from an atomic counter (the result cannot depend on who ran what),
// with `progress` as above; fails (naming `what`) when progress stops it.
core::Result<void> forEachAoPoint(std::size_t count, const AoRaytraceSettings& settings,
                                  const std::function<void(std::size_t)>& perPoint,
                                  const AoProgress& progress, const char* what);

// AO at each point (normals unit length; a zero normal gives AO 1).
core::Result<std::vector<double>> raytraceAoAtPoints(const RayScene& scene,
                                                     std::span<const glm::dvec3> points,
                                                     std::span<const glm::dvec3> normals,
                                                     const AoRaytraceSettings& settings,
                                                     const AoProgress& progress = {});

// AO for each pixel of a read-back G-buffer (GL row order, as ssaoReference);
// the scene must be in view space. Sky pixels get 1.
core::Result<std::vector<double>> raytraceAo(const RayScene& scene, const GBufferView& gbuffer,
                                             const glm::mat4& projection,
                                             const AoRaytraceSettings& settings,
                                             const AoProgress& progress = {});

}  // namespace fovea::reference
