# cmake --install [--prefix P]: what a host needs to embed GD-SSAO with
# find_package(fovea CONFIG REQUIRED) and fovea::engine (docs/install.md):
#   lib/libfovea_engine.a, lib/libfovea_data_dir.a   the runtime; dataDir()'s installed build
#   include/fovea/engine/...                           the runtime modules' headers
#   share/fovea/shaders/...                            the GLSL, read at run time
#   lib/cmake/fovea/foveaConfig.cmake (+ version, targets)
# image/ and reference/ (OpenImageIO, Embree), the tools and the game are not
# installed.
include(CMakePackageConfigHelpers)

set(FOVEA_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fovea)
set(FOVEA_INSTALL_SHADER_DIR ${CMAKE_INSTALL_DATADIR}/fovea/shaders)

set_target_properties(fovea_engine PROPERTIES EXPORT_NAME engine)
set_target_properties(fovea_data_dir_installed PROPERTIES OUTPUT_NAME fovea_data_dir)
install(TARGETS fovea_engine fovea_data_dir_installed EXPORT foveaTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Every header of the runtime modules. gltf_model.hpp is the glTF importer's
# own (it includes tinygltf, whose headers a host need not have).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fovea/engine
        FILES_MATCHING PATTERN "*.hpp"
        PATTERN "image" EXCLUDE
        PATTERN "reference" EXCLUDE
        PATTERN "gltf_model.hpp" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${FOVEA_INSTALL_SHADER_DIR})

install(EXPORT foveaTargets NAMESPACE fovea:: DESTINATION ${FOVEA_INSTALL_CMAKE_DIR})
configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/foveaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/foveaConfig.cmake
  INSTALL_DESTINATION ${FOVEA_INSTALL_CMAKE_DIR}
  PATH_VARS FOVEA_INSTALL_SHADER_DIR)
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/foveaConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/foveaConfig.cmake ${PROJECT_BINARY_DIR}/foveaConfigVersion.cmake
        DESTINATION ${FOVEA_INSTALL_CMAKE_DIR})
