#pragma once
// A centripetal Catmull-Rom spline (alpha = 1/2) through a list of points,
// written per segment as a cubic Hermite curve whose tangents come from the
// non-uniform knots t(i+1) = t(i) + |P(i+1) − P(i)|^½. Because the tangent
// at a key is computed once from its neighbours and shared by the two
// segments meeting there, the curve is C1 in the knot parameter; centripetal
// knots keep it free of cusps and self-intersections inside a segment.
//
// On top sits an arc-length table, so `atDistance(s)` moves at constant speed.
// Points closer than kMergeDistanceM to the previous one are dropped (they
// would give zero-length knot intervals and divide by zero).
#include <vector>

#include <glm/glm.hpp>

namespace fovea::anim {

inline constexpr float kMergeDistanceM = 1e-3f;  // 1 mm

class CentripetalSpline {
 public:
  explicit CentripetalSpline(const std::vector<glm::vec3>& points);

  std::size_t segmentCount() const { return points_.size() - 1; }  // 0 for a single point
  const std::vector<glm::vec3>& points() const { return points_; }
  // Total knot span, the sum of |P(i+1) − P(i)|^½.
  double knotLength() const { return knots_.back(); }
  double arcLength() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

  // Position and derivative d/dt at knot parameter t in [0, knotLength()].
  glm::dvec3 position(double t) const;
  glm::dvec3 derivative(double t) const;
  // Position after the arc length s (clamped to [0, arcLength()]).
  glm::dvec3 atDistance(double s) const;
  // The knot parameter where the arc length s is reached.
  double knotAtDistance(double s) const;
  double knotOfPoint(std::size_t i) const { return knots_[i]; }

 private:
  struct Segment {
    glm::dvec3 p0, p1, m0, m1;  // Hermite end points and tangents (scaled by the interval)
  };
  std::size_t segmentAt(double t) const;
  double localU(std::size_t segment, double t) const;

  std::vector<glm::vec3> points_;
  std::vector<double> knots_;
  std::vector<Segment> segments_;
  // Arc length at regular knot steps (kTableSteps per segment), for inversion.
  std::vector<double> tableKnot_;
  std::vector<double> cumulative_;
};

}  // namespace fovea::anim
