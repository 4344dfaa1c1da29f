# fovea::image — image files and metrics; its own library because of
# OpenImageIO (only in engine/image, DESIGN.md), which a host embedding
# GD-SSAO does not need. Not installed.
add_library(fovea_image STATIC
  image_file.cpp
  metrics.cpp)
add_library(fovea::image ALIAS fovea_image)
target_link_libraries(fovea_image PUBLIC fovea::engine PRIVATE PkgConfig::OIIO fovea_warnings)
