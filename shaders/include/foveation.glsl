// The per-pixel SSAO sample budget N(E) of GD-SSAO (paper Sect. 3.2), the GPU
// twin of fovea::foveation::sampleCountAt (engine/foveation/sample_budget.*).
// Both use only float multiplications and additions in the same order, and
// `precise` forbids the compiler to fuse or reorder them, so the two give
// equal integers at every pixel. The uniforms come from
// foveation::SampleBudget (set by passes::setFoveationUniforms).
#ifndef FOVEA_FOVEATION_GLSL
#define FOVEA_FOVEATION_GLSL

#include "common.glsl"  // the constants; topLeftPixel, which the budget's callers need

uniform vec2 foveaCmPerPx;
uniform vec2 foveaHalfSizePx;
uniform float foveaDistanceCm;
uniform vec3 foveaGazeCm;
uniform int foveaMinSamples;
uniform int foveaMaxSamples;
// tan²(E_k) for k = Nmin+1 .. Nmax; -1 where N >= k is never reached.
uniform float foveaTan2Thresholds[FOVEA_MAX_SAMPLES];

// pixel: integer pixel, origin top-left (+y down), as the CPU side counts.
int foveatedSampleCount(ivec2 pixel) {
  // A uniform budget (full-frame mode, foveation::uniformSampleBudget): the
  // same count as the search below would give, without computing it.
  if (foveaMinSamples == foveaMaxSamples) return foveaMinSamples;
  precise float px = ((float(pixel.x) + 0.5) - foveaHalfSizePx.x) * foveaCmPerPx.x;
  precise float py = (foveaHalfSizePx.y - (float(pixel.y) + 0.5)) * foveaCmPerPx.y;
  precise float pz = -foveaDistanceCm;
  vec3 g = foveaGazeCm;
  precise float cx = py * g.z - pz * g.y;
  precise float cy = pz * g.x - px * g.z;
  precise float cz = px * g.y - py * g.x;
  precise float cross2 = (cx * cx + cy * cy) + cz * cz;
  precise float dotAG = (px * g.x + py * g.y) + pz * g.z;
  if (dotAG <= 0.0) return foveaMinSamples;
  precise float dot2 = dotAG * dotAG;
  // The thresholds fall with k, and multiplying by dot2 > 0 keeps their
  // order in float, so "cross2 <= threshold(i)·dot2" holds for a prefix of i:
  // a binary search for its length gives the same integer as counting (the
  // CPU counts) in log2(Nmax − Nmin) steps instead of Nmax − Nmin.
  int lo = 0;                                  // thresholds known to hold: [0, lo)
  int hi = foveaMaxSamples - foveaMinSamples;  // thresholds known to fail: [hi, ...)
  while (lo < hi) {
    int mid = (lo + hi) / 2;
    precise float limit = foveaTan2Thresholds[mid] * dot2;
    if (cross2 <= limit) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return foveaMinSamples + lo;
}

// n(E) = clamp(s·fc(E)/f_d, 0, 1) at a pixel: the region-of-interest mask of
// the paper's Fig. 4 (white where the display, not the eye, limits). For
// viewing only; the sample count above does not go through it.
uniform float foveaScale;
uniform float foveaDisplayLimitCpd;

float foveaNormalizedResolution(ivec2 pixel) {
  vec3 a = vec3(((float(pixel.x) + 0.5) - foveaHalfSizePx.x) * foveaCmPerPx.x,
                (foveaHalfSizePx.y - (float(pixel.y) + 0.5)) * foveaCmPerPx.y, -foveaDistanceCm);
  float eccentricityDeg = degrees(atan(length(cross(a, foveaGazeCm)), dot(a, foveaGazeCm)));
  float cutoffCpd = FOVEA_FOVEAL_CUTOFF_CPD * FOVEA_HALF_CUTOFF_ECCENTRICITY_DEG /
                    (FOVEA_HALF_CUTOFF_ECCENTRICITY_DEG + eccentricityDeg);
  return clamp(foveaScale * cutoffCpd / foveaDisplayLimitCpd, 0.0, 1.0);
}

#endif  // FOVEA_FOVEATION_GLSL
