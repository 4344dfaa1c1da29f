# fovea::engine — one static library; each module folder adds its own sources
# with target_sources() so that modules can be worked on independently.
add_library(fovea_engine STATIC)
add_library(fovea::engine ALIAS fovea_engine)
target_include_directories(fovea_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fovea_engine
  PUBLIC glm::glm nlohmann_json::nlohmann_json PkgConfig::EPOXY Threads::Threads
  PRIVATE fovea_warnings)
target_compile_definitions(fovea_engine PUBLIC
  GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL
  FOVEA_DEFAULT_SHADER_DIR="${FOVEA_SHADER_DIR}")

# Every folder under engine/ with a CMakeLists.txt is a module.
file(GLOB module_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${module_lists})
  get_filename_component(module_dir ${list} DIRECTORY)
  add_subdirectory(${module_dir})
endforeach()
