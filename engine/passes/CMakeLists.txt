target_sources(fovea_engine PRIVATE
  demo_frame.cpp
  shader_catalog.cpp)
