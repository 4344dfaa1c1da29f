#pragma once
// Where everything in the generated cathedral is, in metres: y up, the floor
// at y = 0, the entrance (inner face of the facade) at z = 0 and the nave
// running along -z. docs/cathedral.md repeats these numbers for camera paths.
namespace fovea::assets::cathedral {

// Nave: six bays of 5 m between the two arcades, z from 0 to -30.
constexpr int kBays = 6;
constexpr double kBayLength = 5.0;
constexpr double kNaveEndZ = -kBays * kBayLength;           // -30: start of the choir
constexpr double kArcadeX = 4.0;                            // column axes at x = +-4
constexpr double kArcadeWallHalf = 0.35;                    // arcade walls x in +-[3.65, 4.35]
constexpr double kNaveInnerX = kArcadeX - kArcadeWallHalf;  // 3.65
constexpr double kColumnRadius = 0.42;
constexpr double kCapitalTop = 6.0;  // arches spring here
constexpr double kArchRadius = 2.0;  // arcade arches: crown at 8.0
constexpr double kAbacusHalf = 0.5;  // square top of the capital
constexpr double kClerestorySill = 10.5;
constexpr double kClerestoryTop = 11.6;
constexpr double kVaultSpring = 12.0;  // nave barrel vault: inner radius 3.65, crown 15.65

// Side aisles between the arcades and the outer walls.
constexpr double kAisleOuterX = 7.5;  // inner face of the outer walls
constexpr double kOuterWallThickness = 0.8;
constexpr double kAisleVaultSpring = 8.4;
constexpr double kAisleVaultThickness = 0.25;
constexpr double kAisleWindowSill = 2.8;
constexpr double kAisleWindowSpringline = 5.2;  // round heads of radius 0.6 above
constexpr double kAisleWindowHalfWidth = 0.6;

// Facade: z in [0, 0.8], a round-headed door and a rose window.
constexpr double kFacadeThickness = 0.8;
constexpr double kDoorHalfWidth = 1.2;
constexpr double kDoorSpringline = 3.5;  // crown at 4.7
constexpr double kRoseCentreY = 11.0;
constexpr double kRoseRadius = 1.8;

// Choir z in [-30, -34], then the apse: a half circle about (0, -34).
constexpr double kApseCentreZ = -34.0;
constexpr double kApseWallHeight = 12.0;
constexpr double kChancelHeight = 0.45;   // three steps of 0.15
constexpr double kChancelFrontZ = -29.5;  // the steps lie in z in [-29.15, -28.45]
constexpr double kStepRise = 0.15;
constexpr double kStepDepth = 0.35;

// Furniture.
constexpr double kAltarZ = -34.0;
constexpr int kPewRows = 18;
constexpr double kFirstPewZ = -6.0;
constexpr double kPewSpacing = 1.05;
constexpr double kPewInnerX = 0.8;  // central aisle |x| < 0.8 stays free for walking
constexpr double kPewOuterX = 3.2;

}  // namespace fovea::assets::cathedral
