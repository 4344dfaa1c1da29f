#pragma once
// The gaze-dependent contrast sensitivity model of the paper (Sect. 3.1-3.2)
// and the sample budget it gives SSAO:
//
//   fc(E) = E1·E2 / (E2 + E)                 cut-off frequency, cpd (Eq. 2)
//   n(E)  = clamp(s·fc(E) / f_d, 0, 1)       f_d: the display's limit
//   N(E)  = round(Nmin + (Nmax − Nmin)·n(E)) samples, rounding halves up
//
// E1 = 43.1 cpd, E2 = 3.118°. f_d is half the display's pixels per degree
// (Nyquist), measured at the screen centre on the render-pixel grid: that is
// the finest pattern the rendered image can hold there. s ≥ 1 widens the
// fovea for viewers with a large calibration error.
#include <string>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"

namespace fovea::foveation {

inline constexpr double kFovealCutoffCpd = 43.1;             // E1
inline constexpr double kHalfCutoffEccentricityDeg = 3.118;  // E2
// Nmax's upper bound: the SSAO kernel's length and GTAO's largest budget
// (ao::maxSsaoKernelSize, ao::gtaoMaxSamples; foveation may not include ao).
// The shaders' copies of these three are in shaders/include/constants.glsl;
// tests/unit/shaders/shader_constants_test.cpp holds each pair equal.
inline constexpr int kMaxSamples = 64;

struct FoveationSettings {
  int minSamples = 2;                       // Nmin
  int maxSamples = 32;                      // Nmax
  double scale = 1.0;                       // s, >= 1
  PixelGrid limitGrid = PixelGrid::render;  // where f_d is measured

  // Nmin in [1, Nmax], Nmax in [Nmin, kMaxSamples], s finite and >= 1; names `source`.
  core::Result<void> validate(const std::string& source) const;
};

double cutoffFrequencyCpd(double eccentricityDeg);
// Half the pixels per degree at the screen centre, on `grid`.
double displayLimitCpd(const DisplayGeometry& display, PixelGrid grid = PixelGrid::render);
double normalizedResolution(double eccentricityDeg, double displayLimitCpd, double scale);
int samplesForEccentricity(double eccentricityDeg, double displayLimitCpd,
                           const FoveationSettings& settings);

// The largest eccentricity (degrees) at which N(E) >= k, or a negative value
// when no eccentricity reaches k. N(E) is non-increasing, so
// N(E) = Nmin + #{k in Nmin+1..Nmax : E <= threshold(k)}.
double eccentricityThresholdDeg(int k, double displayLimitCpd, const FoveationSettings& settings);

}  // namespace fovea::foveation
