# render: the bridge from the scene (CPU data, ECS) to the passes: draw lists
# and light lists, and the GPU mesh and texture caches they point into.
target_sources(fovea_engine PRIVATE
  collect_draws.cpp
  collect_lights.cpp
  frame_lists.cpp
  frustum.cpp
  gpu_mesh.cpp
  gpu_textures.cpp)
