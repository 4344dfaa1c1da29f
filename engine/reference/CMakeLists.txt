# fovea::reference — CPU references: plain C++ twins of GPU passes, for
# tests, the bench and the tools to compare against. Its own library: the
# runtime (fovea::engine) never uses it, and it needs Embree and, through
# fovea::image, OpenImageIO. Not installed.
add_library(fovea_reference STATIC
  octahedral.cpp
  bilateral_blur_reference.cpp
  converged_ssao.cpp
  gbuffer_view.cpp
  ssao_reference.cpp
  ao_temporal_reference.cpp
  gtao_reference.cpp
  lighting.cpp
  auto_exposure.cpp
  composite.cpp
  foveated_metrics.cpp
  fft.cpp
  contrast_sensitivity.cpp
  displayed_luminance.cpp
  jnd_bands.cpp
  jnd.cpp
  jnd_masking.cpp
  jod.cpp
  image_comparison.cpp
  ao_raytrace.cpp
  heightfield_ao.cpp)
add_library(fovea::reference ALIAS fovea_reference)
# Embree (ray-traced ground-truth AO) only in engine/reference.
target_link_libraries(fovea_reference PUBLIC fovea::image fovea::engine
                                      PRIVATE embree fovea_warnings)
