#include "engine/anim/centripetal_spline.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::anim {
namespace {

constexpr int kTableSteps = 64;  // per segment; Newton steps refine between entries

// The Hermite basis and its derivative at u in [0, 1].
glm::dvec3 hermite(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& m0,
                   const glm::dvec3& m1, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 +
         (u3 - u2) * m1;
}
glm::dvec3 hermiteDerivative(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& m0,
                             const glm::dvec3& m1, double u) {
  const double u2 = u * u;
  return (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 +
         (3 * u2 - 2 * u) * m1;
}

// Gauss-Legendre (5 points) of |dp/dt| over [a, b]: exact enough for the
// table since the speed of a cubic is smooth.
template <class Speed>
double integrate(Speed speed, double a, double b) {
  static constexpr double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                  0.9061798459386640};
  static constexpr double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                  0.2369268850561891, 0.2369268850561891};
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += w[i] * speed(mid + half * x[i]);
  return sum * half;
}

}  // namespace

CentripetalSpline::CentripetalSpline(const std::vector<glm::vec3>& points) {
  for (const glm::vec3& p : points)
    if (points_.empty() || glm::distance(p, points_.back()) >= kMergeDistanceM)
      points_.push_back(p);
  if (points_.empty()) points_.push_back(glm::vec3(0.0f));
  const std::size_t n = points_.size();
  knots_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    knots_[i] = knots_[i - 1] +
                std::sqrt(glm::distance(glm::dvec3(points_[i]), glm::dvec3(points_[i - 1])));
  if (n == 1) {
    tableKnot_ = {0.0};
    cumulative_ = {0.0};
    return;
  }
  // Phantom end points mirror the neighbours, so the ends get the tangent
  // of the chord rather than zero.
  auto point = [&](long i) -> glm::dvec3 {
    if (i < 0) return 2.0 * glm::dvec3(points_[0]) - glm::dvec3(points_[1]);
    if (i >= static_cast<long>(n))
      return 2.0 * glm::dvec3(points_[n - 1]) - glm::dvec3(points_[n - 2]);
    return glm::dvec3(points_[static_cast<std::size_t>(i)]);
  };
  auto knot = [&](long i) -> double {
    if (i < 0) return -(knots_[1] - knots_[0]);
    if (i >= static_cast<long>(n)) return knots_[n - 1] + (knots_[n - 1] - knots_[n - 2]);
    return knots_[static_cast<std::size_t>(i)];
  };
  // Tangent d/dt at key i from its neighbours (the non-uniform Catmull-Rom
  // tangent, equal to the Barry-Goldman pyramid's derivative at the key).
  auto tangent = [&](long i) -> glm::dvec3 {
    const glm::dvec3 a = point(i - 1), b = point(i), c = point(i + 1);
    const double ta = knot(i - 1), tb = knot(i), tc = knot(i + 1);
    return (b - a) / (tb - ta) - (c - a) / (tc - ta) + (c - b) / (tc - tb);
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double span = knots_[i + 1] - knots_[i];
    const long k = static_cast<long>(i);
    segments_.push_back({point(k), point(k + 1), tangent(k) * span, tangent(k + 1) * span});
  }
  tableKnot_.push_back(0.0);
  cumulative_.push_back(0.0);
  auto speed = [this](double t) { return glm::length(derivative(t)); };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (int step = 1; step <= kTableSteps; ++step) {
      const double a = tableKnot_.back();
      const double b = knots_[i] + (knots_[i + 1] - knots_[i]) * step / kTableSteps;
      tableKnot_.push_back(b);
      cumulative_.push_back(cumulative_.back() + integrate(speed, a, b));
    }
  }
}

std::size_t CentripetalSpline::segmentAt(double t) const {
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t);
  const auto index = static_cast<std::size_t>(std::max<long>(0, it - knots_.begin() - 1));
  return std::min(index, segments_.size() - 1);
}

double CentripetalSpline::localU(std::size_t segment, double t) const {
  const double span = knots_[segment + 1] - knots_[segment];
  return std::clamp((t - knots_[segment]) / span, 0.0, 1.0);
}

glm::dvec3 CentripetalSpline::position(double t) const {
  if (segments_.empty()) return glm::dvec3(points_[0]);
  const std::size_t i = segmentAt(t);
  const Segment& s = segments_[i];
  return hermite(s.p0, s.p1, s.m0, s.m1, localU(i, t));
}

glm::dvec3 CentripetalSpline::derivative(double t) const {
  if (segments_.empty()) return glm::dvec3(0.0);
  const std::size_t i = segmentAt(t);
  const Segment& s = segments_[i];
  const double span = knots_[i + 1] - knots_[i];
  return hermiteDerivative(s.p0, s.p1, s.m0, s.m1, localU(i, t)) / span;
}

double CentripetalSpline::knotAtDistance(double s) const {
  if (segments_.empty() || arcLength() <= 0.0) return 0.0;
  s = std::clamp(s, 0.0, arcLength());
  const auto it = std::lower_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t hi = std::clamp<std::size_t>(static_cast<std::size_t>(it - cumulative_.begin()),
                                                 1, cumulative_.size() - 1);
  const std::size_t lo = hi - 1;
  const double a = tableKnot_[lo], b = tableKnot_[hi];
  const double span = cumulative_[hi] - cumulative_[lo];
  double t = span > 0.0 ? a + (b - a) * (s - cumulative_[lo]) / span : a;
  // Newton on length(a..t) − s = 0, kept inside the table interval.
  auto speed = [this](double x) { return glm::length(derivative(x)); };
  for (int iteration = 0; iteration < 4; ++iteration) {
    const double v = speed(t);
    if (!(v > 1e-12)) break;
    const double error = cumulative_[lo] + integrate(speed, a, t) - s;
    t = std::clamp(t - error / v, a, b);
  }
  return t;
}

glm::dvec3 CentripetalSpline::atDistance(double s) const { return position(knotAtDistance(s)); }

}  // namespace fovea::anim
