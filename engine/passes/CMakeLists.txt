target_sources(fovea_engine PRIVATE
  bilateral_blur.cpp
  demo_frame.cpp
  ssao.cpp
  foveation_uniforms.cpp
  foveation_views.cpp
  gd_ssao.cpp
  host_gbuffer.cpp
  present.cpp
  shader_catalog.cpp
  # deferred pipeline
  composite.cpp
  composite_frame.cpp
  frustum.cpp
  gbuffer.cpp
  gbuffer_textures.cpp
  lighting.cpp
  # the GPU mesh lives with the scene; listed here so scene/CMakeLists.txt stays its owner's
  ../scene/gpu_mesh.cpp)
