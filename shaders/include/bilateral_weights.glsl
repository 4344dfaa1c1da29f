// The joint bilateral weights of the AO blur (bilateral_blur.comp) and of
// multi-rate AO's upsampler (ao_upsample.frag), so that the two reject the
// same neighbours: a sample's weight falls with its distance from the centre
// pixel's tangent plane, relative to the centre's view depth (scale-free, and
// flat floors at grazing angles keep full weight), and with the angle between
// their normals. CPU twin: engine/reference/bilateral_blur_reference.cpp.
// Each caller multiplies the two weights into its own (the upsampler's
// bilinear weight first), in the order its twin uses.
#ifndef FOVEA_BILATERAL_WEIGHTS_GLSL
#define FOVEA_BILATERAL_WEIGHTS_GLSL

// The plane distance at which the depth weight reaches 0, for a centre at
// view z `centreZ` (negative) and a tolerance relative to its depth.
float bilateralPlaneTolerance(float relativeDepthThreshold, float centreZ) {
  return relativeDepthThreshold * -centreZ;
}

// How far `position` lies from the plane through `centre` with unit normal
// `centreNormal` (view space).
float bilateralPlaneDistance(vec3 position, vec3 centre, vec3 centreNormal) {
  return abs(dot(position - centre, centreNormal));
}

// 1 on the plane, falling linearly to 0 at `planeTolerance`.
float bilateralDepthWeight(float planeDistance, float planeTolerance) {
  return clamp(1.0 - planeDistance / planeTolerance, 0.0, 1.0);
}

// 1 for equal normals, falling linearly in the cosine to 0 at `cosThreshold`.
float bilateralNormalWeight(vec3 centreNormal, vec3 normal, float cosThreshold) {
  return clamp((dot(centreNormal, normal) - cosThreshold) / (1.0 - cosThreshold), 0.0, 1.0);
}

#endif  // FOVEA_BILATERAL_WEIGHTS_GLSL
