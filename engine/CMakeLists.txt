# fovea::engine — the runtime, one static library: every module but image/
# and reference/, which are libraries of their own (fovea::image needs
# OpenImageIO, fovea::reference Embree) so that a host embedding GD-SSAO
# needs neither. Each module folder adds its own sources with
# target_sources() so that modules can be worked on independently.
# Installed and exported as fovea::engine (cmake/FoveaInstall.cmake).
add_library(fovea_engine STATIC)
add_library(fovea::engine ALIAS fovea_engine)
target_include_directories(fovea_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fovea>)
target_compile_features(fovea_engine PUBLIC cxx_std_23)  # std::expected in the headers
# Private dependencies of a static library are still linked by whoever links
# it; the installed package finds each (cmake/foveaConfig.cmake.in).
# core::dataDir() comes from the source tree's build here, the installed
# one in an install (engine/core/CMakeLists.txt).
target_link_libraries(fovea_engine
  PUBLIC glm::glm nlohmann_json::nlohmann_json PkgConfig::EPOXY Threads::Threads
  PRIVATE $<BUILD_INTERFACE:fovea_warnings>
          $<BUILD_INTERFACE:fovea_data_dir_source_tree> $<INSTALL_INTERFACE:fovea::data_dir>)
target_compile_definitions(fovea_engine PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

if(FOVEA_PARSERS_ONLY)
  # The parsers of outside input (glTF, scene files, gaze traces, the trackers'
  # protocols, shader includes) and the modules they use; of gpu/ only the
  # GL-free shader source handling. No GL wrappers, graph, passes, render,
  # image or reference.
  foreach(module core ecs anim ao foveation gaze scene)
    add_subdirectory(${module})
  endforeach()
  include(${CMAKE_CURRENT_SOURCE_DIR}/gpu/shader_sources.cmake)
  return()
endif()

# Every folder under engine/ with a CMakeLists.txt is a module.
file(GLOB module_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${module_lists})
  get_filename_component(module_dir ${list} DIRECTORY)
  add_subdirectory(${module_dir})
endforeach()
