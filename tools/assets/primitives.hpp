#pragma once
// Closed primitives built from 2D profiles, the vocabulary of the generated
// cathedral: boxes, prisms (a profile extruded), sweeps (a profile carried
// along a path of frames: arches, vaults, ribs) and lathes (a profile turned
// about an axis: columns, candlesticks, lamps). All emit into a TriangleList
// for weldSolid.
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "tools/assets/solid.hpp"

namespace fovea::assets {

// Triangles of a simple polygon (any winding, no repeated or collinear
// neighbouring points) by ear clipping, as index triples counter-clockwise.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<glm::dvec2>& polygon);

// A placement of the 2D profile plane: profile point p sits at
// origin + p.x * u + p.y * v.
struct ProfileFrame {
  glm::dvec3 origin{0.0};
  glm::dvec3 u{1.0, 0.0, 0.0};
  glm::dvec3 v{0.0, 1.0, 0.0};
  glm::dvec3 place(const glm::dvec2& p) const { return origin + p.x * u + p.y * v; }
};

// The profile (a simple closed polygon) carried through the frames; an open
// path is capped at both ends, a closed loop joins the last frame to the first.
void addSweep(TriangleList& out, const std::vector<glm::dvec2>& profile,
              const std::vector<ProfileFrame>& frames, bool closedLoop);

void addBox(TriangleList& out, const glm::dvec3& lo, const glm::dvec3& hi);

// The profile extruded from the plane of `frame` by `extrusion`.
void addPrism(TriangleList& out, const std::vector<glm::dvec2>& profile, const ProfileFrame& frame,
              const glm::dvec3& extrusion);

// A surface of revolution about the vertical line through `base`: the profile
// is (radius, height) points from the axis out and back to the axis, e.g.
// {(0,0), (r,0), (r,h), (0,h)} is a cylinder. `segments` around.
void addLathe(TriangleList& out, const std::vector<glm::dvec2>& profile, const glm::dvec3& base,
              int segments);

// Frames along a circular arc about the point `centre` in the plane spanned
// by the unit vectors `a` (angle 0) and `b` (angle pi/2); each frame's u points
// away from the centre and v along `normalAxis` (perpendicular to the plane).
std::vector<ProfileFrame> arcFrames(const glm::dvec3& centre, const glm::dvec3& a,
                                    const glm::dvec3& b, const glm::dvec3& normalAxis,
                                    double fromRad, double toRad, int segments);

// Profiles.
// A rectangle [x0,x1] x [y0,y1] with a semicircular notch of radius r
// centred at (cx, y0) cut out of its bottom edge: the wall over a round arch.
std::vector<glm::dvec2> archedNotchProfile(double x0, double x1, double y0, double y1, double cx,
                                           double radius, int arcSegments);
// A half annulus (radii r0 < r1, angles 0..pi) centred at the origin: a barrel vault's section.
std::vector<glm::dvec2> halfAnnulusProfile(double r0, double r1, int arcSegments);
std::vector<glm::dvec2> rectangleProfile(double x0, double y0, double x1, double y1);
// A rectangle [x0,x1] x [y0,y1] whose top edge is replaced by a semicircle
// (pew ends, window heads).
std::vector<glm::dvec2> roundTopProfile(double x0, double x1, double y0, double y1,
                                        int arcSegments);
// A circle of n points.
std::vector<glm::dvec2> circleProfile(double radius, int n);

// Segment counts scale with --detail and never fall below a usable minimum.
int scaledSegments(int atDetailOne, double detail, int minimum = 3);

}  // namespace fovea::assets
