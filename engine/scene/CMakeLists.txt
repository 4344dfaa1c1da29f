# scene: components, CPU meshes, glTF import, scene description files and
# loading a scene file for a program.
target_sources(fovea_engine PRIVATE
  aabb.cpp
  camera.cpp
  material.cpp
  mesh_data.cpp
  mesh_renderer.cpp
  transform.cpp
  gltf_accessor.cpp
  gltf_image_loader.cpp
  gltf_import.cpp
  gltf_load.cpp
  gltf_material.cpp
  gltf_primitive.cpp
  scene_description.cpp
  scene_file.cpp
  scene_instantiate.cpp
  scene_json.cpp)
# Debian's libtinygltf is a shared library with the implementation (and stb
# image decoding) built in: no TINYGLTF_IMPLEMENTATION here.
target_link_libraries(fovea_engine PRIVATE TinyGLTF::TinyGLTF)
# stb_image (libstb-dev, which tinygltf's decoder is) reads an image's header
# before tinygltf decodes it (gltf_image_loader.cpp).
target_link_libraries(fovea_engine PRIVATE stb)

# The .glb writer (another module owner) adds its sources here.
include(${CMAKE_CURRENT_LIST_DIR}/gltf_export.cmake OPTIONAL)

# What ${source} stands for in scene files is core::dataDir(): the checkout
# in the build tree, <prefix>/share/fovea when installed.
