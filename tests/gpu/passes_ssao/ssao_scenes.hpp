#pragma once
// The analytic scenes the SSAO tests render.
#include <cmath>

#include "tests/gpu/passes_ssao/synthetic_gbuffer.hpp"

namespace fovea::test {

inline const Plane floorPlane{{0, 0, 0}, {0, 1, 0}};

// Floor and two walls meeting in a concave box corner at (-2, 0, -2).
inline SyntheticScene boxCornerScene() {
  SyntheticScene s;
  s.eye = {1.0, 1.6, 1.2};
  s.target = {-2.0, 0.3, -2.0};
  s.planes = {floorPlane, {{0, 0, -2}, {0, 0, 1}}, {{-2, 0, 0}, {1, 0, 0}}};
  return s;
}

// A unit box standing on an infinite floor; sky above the horizon.
inline SyntheticScene boxOnFloorScene() {
  SyntheticScene s;
  s.eye = {2.2, 1.8, 3.0};
  s.target = {0.0, 0.3, 0.0};
  s.planes = {floorPlane};
  s.boxes = {{{-0.5, 0.0, -0.5}, {0.5, 1.0, 0.5}}};
  return s;
}

// A sphere resting on a floor, seen slightly from above; sky above the horizon.
inline SyntheticScene sphereOnFloorScene() {
  SyntheticScene s;
  s.eye = {0.0, 1.2, 3.0};
  s.target = {0.0, 0.5, 0.0};
  s.planes = {floorPlane};
  s.spheres = {{{0.0, 0.6, 0.0}, 0.6}};
  return s;
}

// Two vertical walls meeting at x = 0 in a 90° concave edge, seen head-on,
// mirror-symmetric about the screen's vertical centre line.
inline SyntheticScene concaveEdgeScene() {
  SyntheticScene s;
  s.eye = {0.0, 0.0, 4.0};
  s.target = {0.0, 0.0, 0.0};
  const double h = 1.0 / std::sqrt(2.0);
  s.planes = {{{0, 0, 0}, {h, 0, h}}, {{0, 0, 0}, {-h, 0, h}}};
  return s;
}

// A floor seen from 1.7 m, pitched so that row 70's centre ray (of `size`'s
// rows) meets it 10 km away (elevation −1.7e-4 rad); the rows above see
// the sky. The near plane is 1 mm.
inline SyntheticScene grazingFloorScene(glm::ivec2 size) {
  SyntheticScene s;
  s.nearM = 0.001f;
  s.eye = {0.0, 1.7, 0.0};
  s.planes = {floorPlane};
  const double f = 1.0 / std::tan(0.5 * s.verticalFovRad);
  const double rowAngle = std::atan(((70 + 0.5) / size.y * 2.0 - 1.0) / f);
  const double pitch = -1.7 / 12000.0 - rowAngle;
  s.target = s.eye + glm::dvec3(0.0, std::sin(pitch), -std::cos(pitch));
  return s;
}

// A wall facing the camera squarely.
inline SyntheticScene facingWallScene(double distanceM) {
  SyntheticScene s;
  s.eye = {0.0, 0.0, distanceM};
  s.target = {0.0, 0.0, 0.0};
  s.planes = {{{0, 0, 0}, {0, 0, 1}}};
  return s;
}

}  // namespace fovea::test
