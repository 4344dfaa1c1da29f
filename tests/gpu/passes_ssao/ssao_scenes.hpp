#pragma once
// The analytic scenes the SSAO tests render.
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

// A wall facing the camera squarely.
inline SyntheticScene facingWallScene(double distanceM) {
  SyntheticScene s;
  s.eye = {0.0, 0.0, distanceM};
  s.target = {0.0, 0.0, 0.0};
  s.planes = {{{0, 0, 0}, {0, 0, 1}}};
  return s;
}

}  // namespace fovea::test
