target_sources(fovea_engine PRIVATE
  demo_frame.cpp
  foveation_uniforms.cpp
  shader_catalog.cpp)
