#include "tools/assets/primitives.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace fovea::assets {
namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

double signedArea(const std::vector<glm::dvec2>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    twice += cross2(polygon[i], polygon[(i + 1) % polygon.size()]);
  return twice / 2.0;
}

// Inside or on the border: a point on an ear's edge blocks it too, which
// keeps the clipped triangles from overlapping their neighbours.
bool inTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b,
                const glm::dvec2& c) {
  constexpr double kTolerance = -1e-12;
  return cross2(b - a, p - a) >= kTolerance && cross2(c - b, p - b) >= kTolerance &&
         cross2(a - c, p - c) >= kTolerance;
}

std::vector<glm::dvec2> counterClockwise(std::vector<glm::dvec2> polygon) {
  if (signedArea(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

}  // namespace

std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<glm::dvec2>& input) {
  const bool reversed = signedArea(input) < 0.0;
  const int n = static_cast<int>(input.size());
  auto original = [&](int i) { return reversed ? n - 1 - i : i; };
  const std::vector<glm::dvec2> polygon = counterClockwise(input);

  std::vector<int> remaining(n);
  for (int i = 0; i < n; ++i) remaining[i] = i;
  std::vector<std::array<int, 3>> triangles;
  while (remaining.size() > 3) {
    const int m = static_cast<int>(remaining.size());
    int ear = -1;
    for (int k = 0; k < m && ear < 0; ++k) {
      const int i0 = remaining[(k + m - 1) % m], i1 = remaining[k], i2 = remaining[(k + 1) % m];
      const glm::dvec2 a = polygon[i0], b = polygon[i1], c = polygon[i2];
      if (cross2(b - a, c - b) <= 1e-12) continue;  // reflex or flat corner
      bool blocked = false;
      for (int j : remaining)
        if (j != i0 && j != i1 && j != i2 && inTriangle(polygon[j], a, b, c)) {
          blocked = true;
          break;
        }
      if (!blocked) ear = k;
    }
    assert(ear >= 0 && "profile is not a simple polygon");
    if (ear < 0) ear = 0;  // release builds: keep going rather than loop forever
    triangles.push_back({remaining[(ear + m - 1) % m], remaining[ear], remaining[(ear + 1) % m]});
    remaining.erase(remaining.begin() + ear);
  }
  triangles.push_back({remaining[0], remaining[1], remaining[2]});
  if (reversed)
    for (auto& t : triangles) t = {original(t[0]), original(t[1]), original(t[2])};
  return triangles;
}

void addSweep(TriangleList& out, const std::vector<glm::dvec2>& input,
              const std::vector<ProfileFrame>& frames, bool closedLoop) {
  const std::vector<glm::dvec2> profile = counterClockwise(input);
  const std::size_t n = profile.size();
  const std::size_t steps = closedLoop ? frames.size() : frames.size() - 1;
  for (std::size_t i = 0; i < steps; ++i) {
    const ProfileFrame& f0 = frames[i];
    const ProfileFrame& f1 = frames[(i + 1) % frames.size()];
    for (std::size_t j = 0; j < n; ++j) {
      const glm::dvec2 p = profile[j], q = profile[(j + 1) % n];
      out.addQuad(f0.place(p), f0.place(q), f1.place(q), f1.place(p));
    }
  }
  if (closedLoop) return;
  // Caps: the first faces back along the path, the last forward.
  const auto caps = triangulatePolygon(profile);
  const ProfileFrame& first = frames.front();
  const ProfileFrame& last = frames.back();
  for (const auto& t : caps) {
    out.add(first.place(profile[t[0]]), first.place(profile[t[2]]), first.place(profile[t[1]]));
    out.add(last.place(profile[t[0]]), last.place(profile[t[1]]), last.place(profile[t[2]]));
  }
}

void addPrism(TriangleList& out, const std::vector<glm::dvec2>& profile, const ProfileFrame& frame,
              const glm::dvec3& extrusion) {
  ProfileFrame end = frame;
  end.origin += extrusion;
  addSweep(out, profile, {frame, end}, false);
}

void addBox(TriangleList& out, const glm::dvec3& lo, const glm::dvec3& hi) {
  ProfileFrame frame;
  frame.origin = {0.0, 0.0, lo.z};
  addPrism(out, rectangleProfile(lo.x, lo.y, hi.x, hi.y), frame, {0.0, 0.0, hi.z - lo.z});
}

void addLathe(TriangleList& out, const std::vector<glm::dvec2>& profile, const glm::dvec3& base,
              int segments) {
  std::vector<ProfileFrame> frames;
  frames.reserve(segments);
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    ProfileFrame frame;
    frame.origin = base;
    frame.u = {std::cos(angle), 0.0, -std::sin(angle)};
    frame.v = {0.0, 1.0, 0.0};
    frames.push_back(frame);
  }
  // Profile points on the axis land on one position in every frame; welding
  // merges them and drops the collapsed triangles, leaving fans at the poles.
  addSweep(out, profile, frames, true);
}

std::vector<ProfileFrame> arcFrames(const glm::dvec3& centre, const glm::dvec3& a,
                                    const glm::dvec3& b, const glm::dvec3& normalAxis,
                                    double fromRad, double toRad, int segments) {
  std::vector<ProfileFrame> frames;
  frames.reserve(segments + 1);
  for (int k = 0; k <= segments; ++k) {
    const double angle = fromRad + (toRad - fromRad) * k / segments;
    ProfileFrame frame;
    frame.origin = centre;
    frame.u = std::cos(angle) * a + std::sin(angle) * b;
    frame.v = normalAxis;
    frames.push_back(frame);
  }
  return frames;
}

std::vector<glm::dvec2> archedNotchProfile(double x0, double x1, double y0, double y1, double cx,
                                           double radius, int arcSegments) {
  assert(x0 < cx - radius && cx + radius < x1 && y0 + radius < y1);
  std::vector<glm::dvec2> points{{x0, y0}, {cx - radius, y0}};
  for (int k = 1; k < arcSegments; ++k) {
    const double angle = std::numbers::pi * (1.0 - static_cast<double>(k) / arcSegments);
    points.push_back({cx + radius * std::cos(angle), y0 + radius * std::sin(angle)});
  }
  points.insert(points.end(), {{cx + radius, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  return points;
}

std::vector<glm::dvec2> halfAnnulusProfile(double r0, double r1, int arcSegments) {
  std::vector<glm::dvec2> points;
  for (int k = 0; k <= arcSegments; ++k) {
    const double angle = std::numbers::pi * k / arcSegments;
    points.push_back({r1 * std::cos(angle), r1 * std::sin(angle)});
  }
  for (int k = arcSegments; k >= 0; --k) {
    const double angle = std::numbers::pi * k / arcSegments;
    points.push_back({r0 * std::cos(angle), r0 * std::sin(angle)});
  }
  return points;
}

std::vector<glm::dvec2> rectangleProfile(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

std::vector<glm::dvec2> roundTopProfile(double x0, double x1, double y0, double y1,
                                        int arcSegments) {
  const double cx = (x0 + x1) / 2.0, radius = (x1 - x0) / 2.0;
  std::vector<glm::dvec2> points{{x0, y0}, {x1, y0}, {x1, y1}};
  for (int k = 1; k < arcSegments; ++k) {
    const double angle = std::numbers::pi * k / arcSegments;
    points.push_back({cx + radius * std::cos(angle), y1 + radius * std::sin(angle)});
  }
  points.push_back({x0, y1});
  return points;
}

std::vector<glm::dvec2> circleProfile(double radius, int n) {
  std::vector<glm::dvec2> points;
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / n;
    points.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return points;
}

int scaledSegments(int atDetailOne, double detail, int minimum) {
  return std::max(minimum, static_cast<int>(std::lround(atDetailOne * detail)));
}

}  // namespace fovea::assets
