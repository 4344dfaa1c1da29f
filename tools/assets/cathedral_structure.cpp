// The cathedral's shell: floor, facade, arcades, clerestory, side aisles,
// vaults, choir and apse (coordinates in cathedral_layout.hpp).
#include <numbers>
#include <string>

#include "tools/assets/cathedral_layout.hpp"
#include "tools/assets/cathedral_parts.hpp"
#include "tools/assets/primitives.hpp"

namespace fovea::assets::cathedral {
namespace {

constexpr double kPi = std::numbers::pi;

const char* sideName(int side) { return side < 0 ? "left" : "right"; }

void box(BuildContext& c, const std::string& part, Material material, glm::dvec3 lo,
         glm::dvec3 hi) {
  TriangleList solid;
  addBox(solid, glm::min(lo, hi), glm::max(lo, hi));
  c.parts.add(part, material, std::move(solid));
}

void prism(BuildContext& c, const std::string& part, Material material,
           const std::vector<glm::dvec2>& profile, const ProfileFrame& frame,
           const glm::dvec3& extrusion) {
  TriangleList solid;
  addPrism(solid, profile, frame, extrusion);
  c.parts.add(part, material, std::move(solid));
}

std::vector<glm::dvec2> mirroredY(std::vector<glm::dvec2> profile) {
  for (auto& p : profile) p.y = -p.y;
  return profile;
}

// A wall in the plane x = const whose profile coordinates are (distance along
// -z from the entrance, height), extruded across its thickness.
ProfileFrame alongNaveFrame(double xFrom) {
  ProfileFrame frame;
  frame.origin = {xFrom, 0.0, 0.0};
  frame.u = {0.0, 0.0, -1.0};
  frame.v = {0.0, 1.0, 0.0};
  return frame;
}

void buildFloor(BuildContext& c) {
  const double outer = kAisleOuterX + kOuterWallThickness;
  box(c, "floor", floorStone, {-outer, -0.3, kApseCentreZ - 4.6}, {outer, 0.0, kFacadeThickness});
}

void buildFacade(BuildContext& c) {
  const int arc = scaledSegments(32, c.detail, 6);
  const double naveX = kArcadeX + kArcadeWallHalf;  // 4.35
  const double outerX = kAisleOuterX + kOuterWallThickness;
  ProfileFrame frame;  // profile (x, y) at z = 0, extruded outwards
  const glm::dvec3 thickness{0.0, 0.0, kFacadeThickness};
  const double roseBottom = kRoseCentreY - kRoseRadius - 0.2;
  for (int side : {-1, 1}) {
    prism(c, "facade", stone,
          rectangleProfile(side * naveX, 0.0, side * kDoorHalfWidth, kDoorSpringline), frame,
          thickness);
    prism(c, "facade", stone, rectangleProfile(side * naveX, 0.0, side * outerX, 10.4), frame,
          thickness);
  }
  prism(c, "facade", stone,
        archedNotchProfile(-naveX, naveX, kDoorSpringline, roseBottom, 0.0, kDoorHalfWidth, arc),
        frame, thickness);
  // The rose window's round opening: two blocks, each with a half-circle notch.
  prism(c, "facade", stone,
        mirroredY(
            archedNotchProfile(-naveX, naveX, -kRoseCentreY, -roseBottom, 0.0, kRoseRadius, arc)),
        frame, thickness);
  prism(c, "facade", stone,
        archedNotchProfile(-naveX, naveX, kRoseCentreY, 14.6, 0.0, kRoseRadius, arc), frame,
        thickness);
  prism(c, "facade", stone, rectangleProfile(-naveX, 14.6, naveX, 16.6), frame, thickness);

  // Tracery: a ring inside the opening, a hub and eight spokes.
  const int ringSegments = scaledSegments(64, c.detail, 12);
  auto ring = arcFrames({0.0, kRoseCentreY, 0.25}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0.0, 2 * kPi,
                        ringSegments);
  ring.pop_back();  // a closed loop repeats no frame
  TriangleList ringSolid;
  addSweep(ringSolid, rectangleProfile(kRoseRadius - 0.25, 0.0, kRoseRadius, 0.3), ring, true);
  c.parts.add("rose_window", stone, std::move(ringSolid));
  ProfileFrame tracery;
  tracery.origin = {0.0, kRoseCentreY, 0.3};
  prism(c, "rose_window", stone, circleProfile(0.3, scaledSegments(24, c.detail, 8)), tracery,
        {0.0, 0.0, 0.2});
  for (int k = 0; k < 8; ++k) {
    const double angle = kPi * k / 4.0 + kPi / 8.0;
    const glm::dvec2 along{std::cos(angle), std::sin(angle)}, across{-along.y, along.x};
    const double r0 = 0.25, r1 = kRoseRadius - 0.2, half = 0.06;
    prism(c, "rose_window", stone,
          {r0 * along - half * across, r1 * along - half * across, r1 * along + half * across,
           r0 * along + half * across},
          tracery, {0.0, 0.0, 0.2});
  }
}

void buildArcade(BuildContext& c, int side) {
  const std::string name = sideName(side);
  const int arc = scaledSegments(32, c.detail, 6);
  const int round = scaledSegments(64, c.detail, 8);
  const double x = side * kArcadeX;
  // Columns: a plinth, a lathe-turned base, shaft and capital, a square abacus.
  const std::vector<glm::dvec2> columnProfile{
      {0.0, 0.25},  {0.55, 0.25}, {0.55, 0.31}, {0.53, 0.36}, {0.55, 0.41}, {0.52, 0.47},
      {0.46, 0.51}, {0.42, 0.55}, {0.42, 5.2},  {0.46, 5.24}, {0.46, 5.31}, {0.42, 5.35},
      {0.44, 5.45}, {0.47, 5.55}, {0.5, 5.64},  {0.5, 5.68},  {0.0, 5.68}};
  for (int k = 0; k <= kBays; ++k) {
    const double z = -k * kBayLength;
    const std::string part = "column_" + name + "_" + std::to_string(k);
    box(c, part, stone, {x - 0.55, 0.0, z - 0.55}, {x + 0.55, 0.25, z + 0.55});
    TriangleList column;
    addLathe(column, columnProfile, {x, 0.0, z}, round);
    c.parts.add(part, stone, std::move(column));
    box(c, part, stone, {x - kAbacusHalf, 5.68, z - kAbacusHalf},
        {x + kAbacusHalf, kCapitalTop, z + kAbacusHalf});
    // A pilaster on the nave face carries the vault rib above the column.
    const double face = side * kNaveInnerX;
    box(c, "pilasters_" + name, stone, {face, kCapitalTop, z - 0.3},
        {face - side * 0.2, kVaultSpring, z + 0.3});
  }
  const ProfileFrame wall = alongNaveFrame(x - kArcadeWallHalf);
  const glm::dvec3 thickness{2 * kArcadeWallHalf, 0.0, 0.0};
  for (int b = 0; b < kBays; ++b) {
    const double z0 = b * kBayLength, z1 = z0 + kBayLength, zc = z0 + kBayLength / 2;
    prism(c, "arcade_" + name, stone,
          archedNotchProfile(z0, z1, kCapitalTop, kClerestorySill, zc, kArchRadius, arc), wall,
          thickness);
    // Archivolt: a moulding following the arch on the nave face.
    const glm::dvec3 centre{side * kNaveInnerX, kCapitalTop, -zc};
    TriangleList moulding;
    addSweep(moulding, rectangleProfile(kArchRadius, 0.0, kArchRadius + 0.2, 0.12),
             arcFrames(centre, {0, 0, -1}, {0, 1, 0}, {-side * 1.0, 0, 0}, 0.0, kPi, arc), false);
    c.parts.add("archivolts_" + name, stone, std::move(moulding));
    // Clerestory: a window of 1.4 x 1.1 m in every bay.
    prism(c, "clerestory_" + name, stone,
          rectangleProfile(z0, kClerestorySill, zc - 0.7, kVaultSpring), wall, thickness);
    prism(c, "clerestory_" + name, stone,
          rectangleProfile(zc + 0.7, kClerestorySill, z1, kVaultSpring), wall, thickness);
    prism(c, "clerestory_" + name, stone,
          rectangleProfile(zc - 0.7, kClerestoryTop, zc + 0.7, kVaultSpring), wall, thickness);
  }
  box(c, "cornice_" + name, stone, {side * kNaveInnerX, 11.85, kApseCentreZ},
      {side * (kNaveInnerX - 0.15), 12.1, 0.0});
}

void buildAisle(BuildContext& c, int side) {
  const std::string name = sideName(side);
  const int arc = scaledSegments(32, c.detail, 6);
  const ProfileFrame wall =
      alongNaveFrame(side > 0 ? kAisleOuterX : -kAisleOuterX - kOuterWallThickness);
  const glm::dvec3 thickness{kOuterWallThickness, 0.0, 0.0};
  const double top = 10.4;
  for (int b = 0; b < kBays; ++b) {
    const double z0 = b * kBayLength, z1 = z0 + kBayLength, zc = z0 + kBayLength / 2;
    const double w = kAisleWindowHalfWidth;
    const std::string part = "outer_wall_" + name;
    prism(c, part, stone, rectangleProfile(z0, 0.0, zc - w, top), wall, thickness);
    prism(c, part, stone, rectangleProfile(zc + w, 0.0, z1, top), wall, thickness);
    prism(c, part, stone, rectangleProfile(zc - w, 0.0, zc + w, kAisleWindowSill), wall, thickness);
    prism(c, part, stone,
          archedNotchProfile(zc - w - 0.4, zc + w + 0.4, kAisleWindowSpringline, top, zc, w, arc),
          wall, thickness);
  }
  const double innerX = kArcadeX + kArcadeWallHalf;  // 4.35
  box(c, "aisle_end_wall_" + name, stone, {side * innerX, 0.0, kNaveEndZ - 0.8},
      {side * (kAisleOuterX + kOuterWallThickness), top, kNaveEndZ});
  // A barrel vault over the aisle and a transverse rib at every column line.
  const double centreX = side * (innerX + kAisleOuterX) / 2;
  const double radius = (kAisleOuterX - innerX) / 2;
  ProfileFrame section;
  section.origin = {centreX, kAisleVaultSpring, 0.0};
  prism(c, "aisle_vault_" + name, stone,
        halfAnnulusProfile(radius, radius + kAisleVaultThickness, scaledSegments(48, c.detail, 8)),
        section, {0.0, 0.0, kNaveEndZ});
  for (int k = 1; k < kBays; ++k) {
    const double z = -k * kBayLength;
    TriangleList rib;
    addSweep(
        rib, rectangleProfile(radius - 0.2, -0.2, radius, 0.2),
        arcFrames({centreX, kAisleVaultSpring, z}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0.0, kPi, arc),
        false);
    c.parts.add("aisle_ribs_" + name, stone, std::move(rib));
    box(c, "aisle_pilasters_" + name, stone, {side * kAisleOuterX, 0.0, z - 0.2},
        {side * (kAisleOuterX - 0.2), kAisleVaultSpring, z + 0.2});
  }
}

void buildNaveVault(BuildContext& c) {
  const double outer = kNaveInnerX + 2 * kArcadeWallHalf;
  ProfileFrame section;
  section.origin = {0.0, kVaultSpring, 0.0};
  prism(c, "nave_vault", stone,
        halfAnnulusProfile(kNaveInnerX, outer, scaledSegments(96, c.detail, 12)), section,
        {0.0, 0.0, kApseCentreZ});
  const int arc = scaledSegments(64, c.detail, 8);
  for (int k = 1; k <= kBays; ++k) {
    TriangleList rib;
    addSweep(rib, rectangleProfile(kNaveInnerX - 0.25, -0.25, kNaveInnerX, 0.25),
             arcFrames({0.0, kVaultSpring, -k * kBayLength}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0.0,
                       kPi, arc),
             false);
    c.parts.add("nave_ribs", stone, std::move(rib));
  }
}

void buildChoir(BuildContext& c, int side) {
  const std::string part = std::string("choir_wall_") + sideName(side);
  const ProfileFrame wall = alongNaveFrame(side * kArcadeX - kArcadeWallHalf);
  const glm::dvec3 thickness{2 * kArcadeWallHalf, 0.0, 0.0};
  const double z0 = -kNaveEndZ, z1 = -kApseCentreZ, zc = (z0 + z1) / 2;
  prism(c, part, stone, rectangleProfile(z0, 0.0, zc - 0.6, kApseWallHeight), wall, thickness);
  prism(c, part, stone, rectangleProfile(zc + 0.6, 0.0, z1, kApseWallHeight), wall, thickness);
  prism(c, part, stone, rectangleProfile(zc - 0.6, 0.0, zc + 0.6, 6.5), wall, thickness);
  prism(c, part, stone,
        archedNotchProfile(zc - 1.0, zc + 1.0, 9.0, kApseWallHeight, zc, 0.6,
                           scaledSegments(24, c.detail, 6)),
        wall, thickness);
}

void buildApse(BuildContext& c) {
  const glm::dvec3 centre{0.0, 0.0, kApseCentreZ};
  const double r0 = kNaveInnerX, r1 = r0 + 2 * kArcadeWallHalf;
  const double windowHalfAngle = 0.16;
  auto sector = [&](double from, double to, double y0, double y1) {
    const int segments =
        scaledSegments(static_cast<int>(std::lround(64 * (to - from) / kPi)) + 1, c.detail, 2);
    TriangleList solid;
    addSweep(solid, rectangleProfile(r0, y0, r1, y1),
             arcFrames(centre, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}, from, to, segments), false);
    c.parts.add("apse_wall", stone, std::move(solid));
  };
  // Three windows, at 45, 90 and 135 degrees, 4 to 9 m high.
  double from = 0.0;
  for (int w = 1; w <= 3; ++w) {
    const double middle = kPi * w / 4.0;
    sector(from, middle - windowHalfAngle, 0.0, kApseWallHeight);
    sector(middle - windowHalfAngle, middle + windowHalfAngle, 0.0, 4.0);
    sector(middle - windowHalfAngle, middle + windowHalfAngle, 9.0, kApseWallHeight);
    from = middle + windowHalfAngle;
  }
  sector(from, kPi, 0.0, kApseWallHeight);

  // Semi-dome: a quarter annulus (radial, height) turned half a circle. Its
  // top profile points sit exactly on the axis, where welding closes them.
  const int arc = scaledSegments(24, c.detail, 6);
  std::vector<glm::dvec2> quarter;
  for (int k = 0; k <= arc; ++k) {
    const double phi = kPi / 2 * k / arc;
    quarter.push_back({k == arc ? 0.0 : r1 * std::cos(phi), kApseWallHeight + r1 * std::sin(phi)});
  }
  for (int k = arc; k >= 0; --k) {
    const double phi = kPi / 2 * k / arc;
    quarter.push_back({k == arc ? 0.0 : r0 * std::cos(phi), kApseWallHeight + r0 * std::sin(phi)});
  }
  TriangleList dome;
  addSweep(dome, quarter,
           arcFrames(centre, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0.0, kPi,
                     scaledSegments(96, c.detail, 8)),
           false);
  c.parts.add("apse_semidome", stone, std::move(dome));
}

}  // namespace

void buildStructure(BuildContext& context) {
  buildFloor(context);
  buildFacade(context);
  for (int side : {-1, 1}) {
    buildArcade(context, side);
    buildAisle(context, side);
    buildChoir(context, side);
  }
  buildNaveVault(context);
  buildApse(context);
}

}  // namespace fovea::assets::cathedral
