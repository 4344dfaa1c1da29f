#pragma once
// GPU copies of scene::MeshData: one immutable vertex buffer (the 32-byte
// interleaved Vertex as it is), one uint32 index buffer and a VAO with
// position / normal / UV at attribute locations 0 / 1 / 2. The registry keeps
// one GpuMesh per MeshHandle (same index as SceneAssets::meshes) and uploads
// each mesh the first time it is asked for, so a scene uploads every mesh once
// however many entities draw it.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "engine/gpu/buffer.hpp"
#include "engine/gpu/vertex_array.hpp"
#include "engine/scene/mesh_data.hpp"
#include "engine/scene/scene_handles.hpp"

namespace fovea::scene {
struct SceneAssets;
}

namespace fovea::render {

// Attribute locations the G-buffer vertex shader declares.
inline constexpr GLuint positionAttribute = 0;
inline constexpr GLuint normalAttribute = 1;
inline constexpr GLuint uvAttribute = 2;

class GpuMesh {
 public:
  explicit GpuMesh(const scene::MeshData& mesh);
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  // Binds the VAO and draws every triangle (the caller sets program and state).
  void draw() const;
  std::size_t indexCount() const { return indexCount_; }
  std::size_t vertexCount() const { return vertexCount_; }

 private:
  gpu::Buffer vertices_;
  gpu::Buffer indices_;
  gpu::VertexArray vao_;
  std::size_t indexCount_ = 0;
  std::size_t vertexCount_ = 0;
};

class GpuMeshRegistry {
 public:
  // The GPU mesh for `handle`, uploaded from `assets` on first use. Handles
  // index one SceneAssets' meshes, so the registry keeps the meshes of each
  // SceneAssets apart (by SceneAssets::id): a second scene's handle 0 is
  // never the first scene's mesh.
  const GpuMesh& get(scene::MeshHandle handle, const scene::SceneAssets& assets);
  bool isUploaded(scene::MeshHandle handle, const scene::SceneAssets& assets) const;
  // How many meshes have been uploaded (each at most once).
  std::size_t uploadCount() const { return uploads_; }

 private:
  std::map<std::uint64_t, std::vector<std::unique_ptr<GpuMesh>>> meshes_;  // by SceneAssets::id
  std::size_t uploads_ = 0;
};

}  // namespace fovea::render
