// dataDir() of the build tree: the source tree, compiled in (only into this
// file and only in the build tree; an install links data_dir_installed.cpp).
#include "engine/core/data_dir.hpp"

namespace fovea::core {

std::filesystem::path dataDir() { return FOVEA_SOURCE_TREE_DIR; }

}  // namespace fovea::core
