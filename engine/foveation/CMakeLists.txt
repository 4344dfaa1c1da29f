# Foveation model: display geometry and eccentricity (GD-CSF and the sample
# budget are added by their own files).
target_sources(fovea_engine PRIVATE
  display_geometry.cpp)
