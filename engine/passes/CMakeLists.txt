target_sources(fovea_engine PRIVATE
  demo_frame.cpp
  foveation_uniforms.cpp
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
