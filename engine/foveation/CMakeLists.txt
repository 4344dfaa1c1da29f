# Foveation model: display geometry and eccentricity, the GD-CSF and the
# per-pixel sample budget.
target_sources(fovea_engine PRIVATE
  ao_rate_tiles.cpp
  display_geometry.cpp
  fovea_gaze.cpp
  gd_csf.cpp
  sample_budget.cpp)
# The per-pixel budget must match the GPU bit for bit: no fused multiply-add.
set_source_files_properties(sample_budget.cpp TARGET_DIRECTORY fovea_engine PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
