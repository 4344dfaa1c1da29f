# CPU references: plain C++ twins of GPU passes, for tests to compare against.
target_sources(fovea_engine PRIVATE
  octahedral.cpp
  bilateral_blur_reference.cpp
  converged_ssao.cpp
  gbuffer_view.cpp
  ssao_reference.cpp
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
  ao_raytrace.cpp
  heightfield_ao.cpp)
# Embree (ray-traced ground-truth AO) only in engine/reference.
target_link_libraries(fovea_engine PRIVATE embree)
