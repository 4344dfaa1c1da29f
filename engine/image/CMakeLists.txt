target_sources(fovea_engine PRIVATE
  image_file.cpp
  metrics.cpp)
# OpenImageIO only in engine/image (DESIGN.md).
target_link_libraries(fovea_engine PRIVATE PkgConfig::OIIO)
