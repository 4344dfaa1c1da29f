// The numbers more than one shader uses, spelled once. Where C++ has the same
// constant, tests/unit/shaders/shader_constants_test.cpp reads this file and
// holds the two equal, so neither can drift on its own: keep each on one line
// as `const TYPE NAME = VALUE;` (the test's parser reads only that form).
#ifndef FOVEA_CONSTANTS_GLSL
#define FOVEA_CONSTANTS_GLSL

// std::numbers::pi_v<float> once the literal is rounded to float.
const float PI = 3.14159265358979323846;

// The GD-CSF's cut-off frequency fc(E) = E1·E2 / (E2 + E) (paper Sect. 3.1):
// E1, the foveal cut-off (foveation::kFovealCutoffCpd), and E2, the
// eccentricity at which it halves (foveation::kHalfCutoffEccentricityDeg).
const float FOVEA_FOVEAL_CUTOFF_CPD = 43.1;
const float FOVEA_HALF_CUTOFF_ECCENTRICITY_DEG = 3.118;

// The most samples a pixel's budget may ask for (Nmax's upper bound,
// foveation::kMaxSamples): the SSAO kernel's length (ao::maxSsaoKernelSize),
// the largest budget GTAO maps to slices and steps (ao::gtaoMaxSamples), and
// so the length of the budget's threshold table (foveation::kMaxThresholds).
const int FOVEA_MAX_SAMPLES = 64;

#endif  // FOVEA_CONSTANTS_GLSL
