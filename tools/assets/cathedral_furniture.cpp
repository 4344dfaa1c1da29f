// The cathedral's furniture: chancel steps and platform, the altar, pews and
// the hymn books left on them (the seed decides where).
#include <numbers>
#include <string>

#include "tools/assets/cathedral_layout.hpp"
#include "tools/assets/cathedral_parts.hpp"
#include "tools/assets/primitives.hpp"

namespace fovea::assets::cathedral {
namespace {

constexpr double kPi = std::numbers::pi;

void box(BuildContext& c, const std::string& part, Material material, glm::dvec3 lo,
         glm::dvec3 hi) {
  TriangleList solid;
  addBox(solid, glm::min(lo, hi), glm::max(lo, hi));
  c.parts.add(part, material, std::move(solid));
}

void buildChancel(BuildContext& c) {
  const double x = kNaveInnerX;
  box(c, "chancel_platform", floorStone, {-x, 0.0, kApseCentreZ},
      {x, kChancelHeight, kChancelFrontZ});
  // The half disc under the apse: a rectangle from the axis out, turned half a circle.
  TriangleList disc;
  addSweep(disc, rectangleProfile(0.0, 0.0, x, kChancelHeight),
           arcFrames({0.0, 0.0, kApseCentreZ}, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0.0, kPi,
                     scaledSegments(64, c.detail, 8)),
           false);
  c.parts.add("chancel_platform", floorStone, std::move(disc));
  for (int step = 1; step <= 3; ++step)
    box(c, "chancel_steps", floorStone, {-x, 0.0, kChancelFrontZ},
        {x, kStepRise * step, kChancelFrontZ + 3 * kStepDepth - kStepDepth * (step - 1)});
}

void buildAltar(BuildContext& c) {
  const double base = kChancelHeight, z = kAltarZ;
  box(c, "altar", stone, {-1.9, base, z - 1.2}, {1.9, base + 0.15, z + 1.2});
  box(c, "altar", stone, {-1.2, base + 0.15, z - 0.5}, {1.2, 1.5, z + 0.5});
  box(c, "altar", stone, {-1.35, 1.5, z - 0.65}, {1.35, 1.6, z + 0.67});
  box(c, "altar_cloth", cloth, {-1.3, 1.6, z - 0.6}, {1.3, 1.62, z + 0.69});
  box(c, "altar_cloth", cloth, {-1.3, 1.25, z + 0.67}, {1.3, 1.62, z + 0.69});
}

// One pew between |x| = kPewInnerX and kPewOuterX; people face the altar (-z).
void buildPew(BuildContext& c, const std::string& part, int side, double zc) {
  const double inner = side * kPewInnerX, outer = side * kPewOuterX;
  const double panel = side * 0.05;
  box(c, part, wood, {inner + panel, 0.43, zc - 0.21}, {outer - panel, 0.48, zc + 0.21});  // seat
  box(c, part, wood, {inner + panel, 0.48, zc + 0.21}, {outer - panel, 0.95, zc + 0.25});  // back
  box(c, part, wood, {inner + panel, 0.78, zc + 0.25}, {outer - panel, 0.80, zc + 0.37});  // shelf
  box(c, part, wood, {inner + panel, 0.80, zc + 0.35}, {outer - panel, 0.86, zc + 0.37});  // lip
  box(c, part, wood, {inner + panel, 0.08, zc - 0.62},
      {outer - panel, 0.16, zc - 0.48});  // kneeler
  // End panels with round tops, profile (z, y) extruded across x.
  for (double x : {inner, outer - panel}) {
    ProfileFrame frame;
    frame.origin = {x, 0.0, 0.0};
    frame.u = {0.0, 0.0, 1.0};
    frame.v = {0.0, 1.0, 0.0};
    TriangleList end;
    addPrism(end, roundTopProfile(zc - 0.62, zc + 0.38, 0.0, 0.5, scaledSegments(12, c.detail, 4)),
             frame, {panel, 0.0, 0.0});
    c.parts.add(part, wood, std::move(end));
  }
}

// A book lying flat, turned by `yaw` about the vertical.
void buildBook(BuildContext& c, glm::dvec3 centre, double yaw) {
  const glm::dvec2 along{std::cos(yaw), std::sin(yaw)}, across{-along.y, along.x};
  const double halfLength = 0.11, halfWidth = 0.075;
  ProfileFrame frame;  // profile (x, z), extruded upwards
  frame.origin = {centre.x, centre.y, centre.z};
  frame.u = {1.0, 0.0, 0.0};
  frame.v = {0.0, 0.0, 1.0};
  TriangleList book;
  addPrism(book,
           {-halfLength * along - halfWidth * across, halfLength * along - halfWidth * across,
            halfLength * along + halfWidth * across, -halfLength * along + halfWidth * across},
           frame, {0.0, 0.03, 0.0});
  c.parts.add("hymn_books", bookCover, std::move(book));
}

void buildPews(BuildContext& c) {
  for (int row = 0; row < kPewRows; ++row) {
    for (int side : {-1, 1}) {
      const double zc = kFirstPewZ - row * kPewSpacing + c.random.uniform(-0.015, 0.015);
      const std::string part = std::string("pew_") + (side < 0 ? "left_" : "right_") +
                               (row < 10 ? "0" : "") + std::to_string(row);
      buildPew(c, part, side, zc);
      // Zero to two hymn books on the seat, anywhere along it.
      const int books = c.random.below(3);
      for (int b = 0; b < books; ++b) {
        const double x = side * c.random.uniform(kPewInnerX + 0.2, kPewOuterX - 0.2);
        buildBook(c, {x, 0.48, zc + c.random.uniform(-0.08, 0.08)}, c.random.uniform(-0.5, 0.5));
      }
    }
  }
}

}  // namespace

void buildFurniture(BuildContext& context) {
  buildChancel(context);
  buildAltar(context);
  buildPews(context);
}

}  // namespace fovea::assets::cathedral
