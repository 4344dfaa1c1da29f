# CPU-side AO definitions that the GPU passes and the CPU references share:
# the SSAO kernel and rotation noise, and the reversed-Z projection helpers.
# Below both passes/ and reference/, so the runtime never includes the oracle.
target_sources(fovea_engine PRIVATE
  gtao_work.cpp
  ssao_kernel.cpp
  view_position.cpp)
