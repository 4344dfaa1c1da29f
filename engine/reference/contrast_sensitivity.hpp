#pragma once
// Contrast sensitivity for the JND metric (jnd.hpp).
//
// Foveal CSF: Barten's simplified formula (P. G. J. Barten, "Contrast
// Sensitivity of the Human Eye and Its Effects on Image Quality", SPIE 1999,
// Eq. 3.26; also "Formula for the contrast sensitivity of the human eye",
// Proc. SPIE 5294, 2004):
//
//   S(u) = a·u·exp(−b·u)·√(1 + c·exp(b·u))
//   a = 540·(1 + 0.7/L)^−0.2 / (1 + 12 / (w·(1 + u/3)²))
//   b = 0.3·(1 + 100/L)^0.15,  c = 0.06
//
// u in cycles per degree, L the adapting luminance in cd/m², w the field
// size in degrees. It peaks near 3–5 cpd at office luminances, as the paper
// says of the CSF (Sect. 3.1), and its peak sensitivity is Barten's own for
// that luminance (≈ 570 near 3.3 cpd at 50 cd/m² on a 43° field: a
// threshold of 0.18 %, grating detection without masking; docs/metrics.md).
//
// Eccentricity (paper Sect. 3.1, Peli et al.): C_t(E, f) = C_t(0, f)·exp(k·f·E).
namespace fovea::reference {

// S(u) at one adapting luminance and field size, with the terms that do not
// depend on u computed once (the JND viewer evaluates millions of u).
class BartenCsf {
 public:
  BartenCsf(double adaptingCdM2, double fieldDeg);
  double operator()(double cyclesPerDegree) const;

 private:
  double a0_, b_, fieldDeg_;
};

double bartenSensitivity(double cyclesPerDegree, double adaptingCdM2, double fieldDeg);

// C_t(E, f) = exp(k·f·E) / S(f).
double contrastThreshold(double eccentricityDeg, double cyclesPerDegree, double k,
                         double adaptingCdM2, double fieldDeg);

}  // namespace fovea::reference
