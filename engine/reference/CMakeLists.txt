# CPU references: plain C++ twins of GPU passes, for tests to compare against.
target_sources(fovea_engine PRIVATE
  octahedral.cpp
  lighting.cpp
  composite.cpp)
