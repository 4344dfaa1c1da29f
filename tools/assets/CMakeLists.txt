# The asset pipeline (included from tools/CMakeLists.txt): the helper library
# behind `fovea bake` and `fovea cathedral`, and the build steps that generate
# assets into ${CMAKE_BINARY_DIR}/assets. OpenMesh is linked here and nowhere
# in the engine.
file(GLOB asset_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
add_library(fovea_assets STATIC ${asset_sources})
target_include_directories(fovea_assets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fovea_assets
  PUBLIC fovea::engine OpenMeshCore OpenMeshTools
  PRIVATE fovea_warnings ZLIB::ZLIB)

# Until engine/scene/CMakeLists.txt includes gltf_export.cmake, the writer is
# compiled here so that the pipeline builds on its own.
get_target_property(engine_sources fovea_engine SOURCES)
if(NOT engine_sources MATCHES "gltf_export\\.cpp")
  target_sources(fovea_assets PRIVATE ${PROJECT_SOURCE_DIR}/engine/scene/gltf_export.cpp)
  target_link_libraries(fovea_assets PRIVATE TinyGLTF::TinyGLTF)
endif()

target_link_libraries(fovea PRIVATE fovea_assets)
