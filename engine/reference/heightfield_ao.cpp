#include "engine/reference/heightfield_ao.hpp"

#include <cmath>
#include <limits>

#include "engine/ao/view_position.hpp"

namespace fovea::reference {
namespace {

// The surface a pixel stands for: its tangent plane (the stored depth's
// position S and the stored normal N) over the pixel's footprint, or, where
// that plane (nearly) passes through the eye, the fronto-parallel plane at
// S's depth.
struct PixelSurface {
  glm::dvec3 normal{0.0};
  double offset = 0.0;  // N·S
  double z = 0.0;       // S.z
  bool sky = true;
  bool plane = false;
};

// How far x lies behind the pixel's surface, in view depth along x's own
// eye ray: > 0 behind (the eye ray to x crosses the surface before x),
// −∞ where the pixel's plane does not cross that eye ray in front of the eye.
double depthBehind(const PixelSurface& s, const glm::dvec3& x) {
  if (!s.plane) return s.z - x.z;
  const double facing = glm::dot(x, s.normal);
  const double scale = s.offset / facing;  // the plane's point on x's eye ray is scale·x
  if (!(scale > 0.0) || !std::isfinite(scale)) return -std::numeric_limits<double>::infinity();
  return -x.z * (1.0 - scale);
}

// The sub-segment a → b of one pixel is occluded when it passes through the
// slab of the pixel's surface `thickness` deep: an end inside it, or one end
// in front and the other beyond it (with an infinite thickness: an end behind
// the surface, exact for its plane). A finite slab crossed and left within
// one pixel with both ends beyond it is not seen.
bool occludes(const PixelSurface& s, const glm::dvec3& a, const glm::dvec3& b, double thickness) {
  if (s.sky) return false;
  const double ga = depthBehind(s, a), gb = depthBehind(s, b);
  const auto inside = [&](double g) { return g > 0.0 && g <= thickness; };
  return inside(ga) || inside(gb) || (ga <= 0.0 && gb > thickness) || (gb <= 0.0 && ga > thickness);
}

// The surfaces and, for skipping empty space, a pyramid of the nearest view
// depth (−z) any pixel's surface reaches within its footprint (level 0) or
// within a block of 2^k × 2^k pixels (level k). A segment of the ray whose
// depth stays at or in front of that over a block cannot be behind any
// surface there (the behind test needs the ray deeper than the surface on
// its own eye ray), so the block is skipped whole.
struct Marcher {
  const std::vector<PixelSurface>& surfaces;
  glm::ivec2 size;
  ao::ReversedZProjection p;
  std::vector<std::vector<double>> nearest;
  std::vector<glm::ivec2> levelSize;
  double thickness;

  Marcher(const std::vector<PixelSurface>& s, glm::ivec2 sz, const ao::ReversedZProjection& proj,
          double thicknessM)
      : surfaces(s), size(sz), p(proj), thickness(thicknessM) {
    std::vector<double> base(surfaces.size(), std::numeric_limits<double>::infinity());
    for (int y = 0; y < size.y; ++y)
      for (int x = 0; x < size.x; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(size.x) +
                              static_cast<std::size_t>(x);
        base[i] = footprintNearest(surfaces[i], x, y);
      }
    nearest.push_back(std::move(base));
    levelSize.push_back(size);
    while (levelSize.back().x > 1 || levelSize.back().y > 1) {
      const glm::ivec2 from = levelSize.back(), to = (from + 1) / 2;
      std::vector<double> next(static_cast<std::size_t>(to.x) * static_cast<std::size_t>(to.y),
                               std::numeric_limits<double>::infinity());
      const std::vector<double>& fine = nearest.back();
      for (int y = 0; y < from.y; ++y)
        for (int x = 0; x < from.x; ++x) {
          double& n = next[static_cast<std::size_t>(y / 2) * static_cast<std::size_t>(to.x) +
                           static_cast<std::size_t>(x / 2)];
          n = std::min(n, fine[static_cast<std::size_t>(y) * static_cast<std::size_t>(from.x) +
                               static_cast<std::size_t>(x)]);
        }
      nearest.push_back(std::move(next));
      levelSize.push_back(to);
    }
  }

  // The eye ray through screen point (sx, sy), scaled to view depth 1.
  glm::dvec3 eyeRay(double sx, double sy) const {
    const double ndcX = sx / size.x * 2.0 - 1.0, ndcY = sy / size.y * 2.0 - 1.0;
    return {(ndcX + p.xOffset) / p.xScale, (ndcY + p.yOffset) / p.yScale, -1.0};
  }

  // The nearest view depth of pixel (x, y)'s surface over its footprint: for
  // a plane, 1/depth is affine in screen position, so its largest value
  // (the nearest point) is at a corner; ∞ where nothing is.
  double footprintNearest(const PixelSurface& s, int x, int y) const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (s.sky) return inf;
    if (!s.plane) return -s.z;
    double maxInverse = 0.0;
    for (int c = 0; c < 4; ++c)
      maxInverse =
          std::max(maxInverse, glm::dot(s.normal, eyeRay(x + (c & 1), y + (c >> 1))) / s.offset);
    // Slightly nearer than computed: the skip must never hide an occluder.
    return maxInverse > 0.0 ? (1.0 - 1e-9) / maxInverse : inf;
  }

  glm::dvec2 screen(const glm::dvec3& x) const {
    const double w = -x.z;
    return {((p.xScale * x.x + p.xOffset * x.z) / w * 0.5 + 0.5) * size.x,
            ((p.yScale * x.y + p.yOffset * x.z) / w * 0.5 + 0.5) * size.y};
  }

  // True when the segment o → e (both in front of the near plane) passes
  // behind the surface of a pixel it crosses on screen.
  //
  // How: the projected segment is walked cell by cell through the pyramid
  // (hierarchical-Z tracing): at each step, the cell of the current level
  // holding the current point, and the screen parameters [ua, ub] where the
  // segment is inside it; the matching 3-D points come from
  // perspective-correct interpolation (x/w and 1/w are linear in screen
  // space). View depth along a straight segment is monotonic, so its largest
  // value over [ua, ub] is at an end: if that is no deeper than the cell's
  // nearest surface the cell is skipped and the walk goes up a level, else
  // down, down to single pixels. Within one pixel the surface is one plane
  // and "behind" is a half-space, so the sub-segment is behind somewhere iff
  // one of its two end points is: every pixel the segment crosses is either
  // skipped with proof or tested exactly, with no step length to choose and
  // no occluder thinner than a step to miss. (A fixed 3-D step would skip
  // pixels where a near surface spans many per step and waste steps where a
  // far one spans a fraction of a pixel.) Cells are entered 1e-7 pixel past
  // their boundary.
  bool occluded(const glm::dvec3& o, const glm::dvec3& e) const {
    const double w0 = -o.z, w1 = -e.z;
    const auto at = [&](double u) {
      const glm::dvec3 num = (1.0 - u) / w0 * o + u / w1 * e;
      const double den = (1.0 - u) / w0 + u / w1;
      return num / den;
    };
    const glm::dvec2 s0 = screen(o), s1 = screen(e), d = s1 - s0;
    const double pixels = glm::length(d);
    const glm::dvec2 nudge = pixels > 0.0 ? d / pixels * 1e-7 : glm::dvec2(0.0);
    constexpr double inf = std::numeric_limits<double>::infinity();
    const int top = static_cast<int>(nearest.size()) - 1;
    int level = 0;
    double ua = 0.0;
    glm::dvec3 xa = o;
    while (true) {
      const glm::dvec2 q = s0 + d * ua + nudge;
      if (!(q.x >= 0.0 && q.y >= 0.0 && q.x < size.x && q.y < size.y))
        return false;  // left the screen: open from there
      const int px = static_cast<int>(q.x), py = static_cast<int>(q.y);
      const int cx = px >> level, cy = py >> level;
      const double x0 = static_cast<double>(cx << level),
                   x1 = static_cast<double>((cx + 1) << level);
      const double y0 = static_cast<double>(cy << level),
                   y1 = static_cast<double>((cy + 1) << level);
      const double exitX = d.x > 0.0 ? (x1 - s0.x) / d.x : d.x < 0.0 ? (x0 - s0.x) / d.x : inf;
      const double exitY = d.y > 0.0 ? (y1 - s0.y) / d.y : d.y < 0.0 ? (y0 - s0.y) / d.y : inf;
      double ub = std::min({exitX, exitY, 1.0});
      if (!(ub > ua)) ub = std::min(1.0, ua + 1e-12);  // a boundary rounding the wrong way
      const glm::dvec3 xb = ub >= 1.0 ? e : at(ub);
      const glm::ivec2 cells = levelSize[static_cast<std::size_t>(level)];
      const double near = nearest[static_cast<std::size_t>(level)]
                                 [static_cast<std::size_t>(cy) * static_cast<std::size_t>(cells.x) +
                                  static_cast<std::size_t>(cx)];
      if (std::max(-xa.z, -xb.z) > near) {
        if (level > 0) {
          --level;
          continue;
        }
        const PixelSurface& s =
            surfaces[static_cast<std::size_t>(py) * static_cast<std::size_t>(size.x) +
                     static_cast<std::size_t>(px)];
        if (occludes(s, xa, xb, thickness)) return true;
      } else {
        level = std::min(level + 1, top);
      }
      if (ub >= 1.0) return false;
      ua = ub;
      xa = xb;
    }
  }
};

}  // namespace

core::Result<std::vector<double>> heightfieldAo(const GBufferView& g, const glm::mat4& projection,
                                                const HeightfieldAoSettings& settings,
                                                const AoProgress& progress) {
  if (auto ok = checkGBufferView(g); !ok) return std::unexpected(ok.error());
  auto p = ao::reversedZProjection(projection);
  if (!p) return std::unexpected(p.error());
  if (!(settings.radiusM > 0.0) || !std::isfinite(settings.radiusM))
    return core::fail("height-field AO: radius ", settings.radiusM, " m is not positive");
  if (settings.raysPerPixel < 1) return core::fail("height-field AO: need at least one ray");
  if (!(settings.thicknessM > 0.0))
    return core::fail("height-field AO: thickness ", settings.thicknessM, " m is not positive");
  const std::size_t n = g.depth.size();
  std::vector<PixelSurface> surfaces(n);
  std::vector<glm::dvec3> points(n);
  for (int y = 0; y < g.size.y; ++y)
    for (int x = 0; x < g.size.x; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(g.size.x) +
                            static_cast<std::size_t>(x);
      if (ao::isSkyDepth(g.depth[i])) continue;
      PixelSurface& s = surfaces[i];
      points[i] = ao::viewPositionFromDepth({x, y}, g.size, g.depth[i], *p);
      s.sky = false;
      s.z = points[i].z;
      const glm::dvec3 normal(g.normals[i]);
      if (glm::dot(normal, normal) > 0.5) {
        s.normal = glm::normalize(normal);
        s.offset = glm::dot(s.normal, points[i]);
        s.plane = std::abs(s.offset) > 1e-9 * glm::length(points[i]);
      }
    }
  const Marcher marcher(surfaces, g.size, *p, settings.thicknessM);
  const double nearZ = -p->nearM;
  std::vector<double> result(n, 1.0);
  auto ok = forEachAoPoint(
      n, settings,
      [&](std::size_t i) {
        const PixelSurface& s = surfaces[i];
        if (s.sky || glm::dot(s.normal, s.normal) < 0.5) return;  // AO 1, as raytraceAo
        const AoRayDirections directions(s.normal, i, settings);
        const glm::dvec3 origin = aoRayOrigin(points[i], s.normal, settings);
        if (!(origin.z < nearZ)) return;  // nothing in front of the near plane is seen
        int open = 0;
        for (int r = 0; r < directions.count(); ++r) {
          const glm::dvec3 d = directions(r);
          double length = settings.radiusM;
          // Clip where the ray comes nearer than the near plane: open from there.
          if (origin.z + length * d.z > nearZ) length = (nearZ - origin.z) / d.z * (1.0 - 1e-12);
          if (!marcher.occluded(origin, origin + length * d)) ++open;
        }
        result[i] = static_cast<double>(open) / directions.count();
      },
      progress, "height-field AO");
  if (!ok) return std::unexpected(ok.error());
  return result;
}

}  // namespace fovea::reference
