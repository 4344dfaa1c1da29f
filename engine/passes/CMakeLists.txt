target_sources(fovea_engine PRIVATE
  ao_input.cpp
  ao_rate_grid.cpp
  ao_temporal.cpp
  ao_upsample.cpp
  bilateral_blur.cpp
  bitmap_font.cpp
  demo_frame.cpp
  ssao.cpp
  ao_frame_reduction.cpp
  foveation_views.cpp
  gd_ssao.cpp
  ao_plan.cpp
  ao_estimator.cpp
  gtao.cpp
  multirate_ao.cpp
  host_gbuffer.cpp
  present.cpp
  shader_catalog.cpp
  text_label.cpp
  # deferred pipeline
  auto_exposure.cpp
  composite.cpp
  deferred_frame.cpp
  gbuffer.cpp
  light_culling.cpp
  lighting.cpp)
