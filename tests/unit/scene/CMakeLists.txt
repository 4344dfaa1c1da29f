fovea_add_gtest(scene_tests LABEL unit SOURCES
  transform_test.cpp
  camera_test.cpp
  aabb_test.cpp
  material_test.cpp
  mesh_data_test.cpp
  gltf_import_test.cpp
  gltf_broken_test.cpp
  scene_description_test.cpp
  scene_instantiate_test.cpp
  scene_file_test.cpp)
