# CPU-side AO definitions that the GPU passes and the CPU references share:
# the SSAO kernel and rotation noise, the reversed-Z projection helpers, and
# the user's AO choice (estimator, radius, intensity) that scene files and
# the command lines read.
# Below both passes/ and reference/, so the runtime never includes the oracle.
target_sources(fovea_engine PRIVATE
  ao_choice.cpp
  gtao_work.cpp
  ssao_kernel.cpp
  view_position.cpp)
