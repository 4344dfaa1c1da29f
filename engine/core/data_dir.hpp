#pragma once
// Where fovea's run-time files are: the folder that holds shaders/ (and, in
// a checkout, assets/). Two builds of this one function exist, and a program
// links exactly one of them (engine/core/CMakeLists.txt):
//  - in the build tree (fovea_data_dir_source_tree): the source tree the
//    build came from, so shader edits show up without an install step;
//  - installed (fovea_data_dir_installed, what find_package(fovea) links):
//    <prefix>/share/fovea found from the running executable, see
//    data_dir_installed.cpp. No path of the source tree is compiled into an
//    installed fovea.
// gpu::shaderRoot() (which $FOVEA_SHADER_DIR overrides) and scene::sourceDir()
// are built on it.
#include <filesystem>

namespace fovea::core {

std::filesystem::path dataDir();

}  // namespace fovea::core
