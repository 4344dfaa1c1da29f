# scene: components, CPU meshes, glTF import, scene description files.
target_sources(fovea_engine PRIVATE
  aabb.cpp
  camera.cpp
  material.cpp
  mesh_data.cpp
  mesh_renderer.cpp
  scene_systems.cpp
  transform.cpp)

# The .glb writer (another module owner) adds its sources here.
include(${CMAKE_CURRENT_LIST_DIR}/gltf_export.cmake OPTIONAL)
