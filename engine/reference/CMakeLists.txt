# CPU references: plain C++ twins of GPU passes, for tests to compare against.
target_sources(fovea_engine PRIVATE
  octahedral.cpp
  bilateral_blur_reference.cpp
  gbuffer_view.cpp
  ssao_kernel.cpp
  ssao_reference.cpp
  view_position.cpp
  lighting.cpp
  composite.cpp)
