# The binary glTF writer (engine/scene/gltf_export.*), included by
# engine/scene/CMakeLists.txt. tinygltf is linked privately: its header stays
# inside scene/gltf*.
target_sources(fovea_engine PRIVATE ${CMAKE_CURRENT_LIST_DIR}/gltf_export.cpp)
target_link_libraries(fovea_engine PRIVATE TinyGLTF::TinyGLTF)
