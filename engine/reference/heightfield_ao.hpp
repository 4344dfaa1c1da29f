#pragma once
// The screen-space limit (docs/ssao.md "Where SSAO's error comes from"): the
// ambient occlusion of the depth buffer's own surface, taken as a height
// field seen from the eye (each pixel's depth occludes everything behind it;
// nothing hidden exists). Rays are the ray-traced reference's (ao_raytrace.hpp:
// the same cosine-weighted directions per pixel, the same radius, binary
// hits), marched through the depth buffer on the CPU instead of traced
// against triangles, so ray-traced AO minus this is what no screen-space
// estimator can see, and this minus an estimator is the estimator's own error.
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/reference/ao_raytrace.hpp"
#include "engine/reference/gbuffer_view.hpp"

namespace fovea::reference {

// radiusM, raysPerPixel, seed, threads and relativeOffset as for raytraceAo.
struct HeightfieldAoSettings : AoRaytraceSettings {
  HeightfieldAoSettings() = default;
  explicit HeightfieldAoSettings(const AoRaytraceSettings& rays) : AoRaytraceSettings(rays) {}
  // How deep behind its surface a pixel occludes (view depth along the eye
  // ray). ∞, the default, is the height field proper: everything behind the
  // depth buffer is solid. A finite thickness is the best a screen-space
  // estimator with that thickness assumption could do.
  double thicknessM = std::numeric_limits<double>::infinity();
};

// AO per pixel (GL row order); sky pixels get 1. A ray is occluded where it
// passes behind the stored surface of a pixel it crosses, within the radius;
// a ray that leaves the screen or comes nearer the eye than the near plane
// is open from there. A pixel's surface is its tangent plane (stored depth
// and normal) over its footprint — the surface SSAO's tangent-plane test
// reads — so a plane seen at any angle is open (a staircase of pixel-centre
// depths would occlude grazing rays), a concave crease is exact to the pixel,
// and a convex edge gets a lip of at most one pixel's footprint.
core::Result<std::vector<double>> heightfieldAo(const GBufferView& gbuffer,
                                                const glm::mat4& projection,
                                                const HeightfieldAoSettings& settings,
                                                const AoProgress& progress = {});

}  // namespace fovea::reference
