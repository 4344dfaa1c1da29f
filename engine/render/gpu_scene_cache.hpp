#pragma once
// The GPU copies a renderer keeps across frames: every mesh and base-colour
// texture of the scenes it draws, each uploaded once on first use and kept
// apart per SceneAssets. It must outlive the graphs whose passes draw from it.
#include "engine/render/gpu_mesh.hpp"
#include "engine/render/gpu_textures.hpp"

namespace fovea::render {

struct GpuSceneCache {
  GpuMeshRegistry meshes;
  GpuTextureRegistry textures;
};

}  // namespace fovea::render
