#include "engine/render/gpu_mesh.hpp"

#include <cassert>
#include <cstddef>
#include <span>

#include "engine/scene/scene_assets.hpp"

namespace fovea::render {

GpuMesh::GpuMesh(const scene::MeshData& mesh)
    : vertices_(gpu::Buffer::fromSpan(mesh.name + " vertices",
                                      std::span<const scene::Vertex>(mesh.vertices))),
      indices_(gpu::Buffer::fromSpan(mesh.name + " indices",
                                     std::span<const std::uint32_t>(mesh.indices))),
      vao_(mesh.name),
      indexCount_(mesh.indices.size()),
      vertexCount_(mesh.vertices.size()) {
  constexpr GLuint binding = 0;
  vao_.setVertexBuffer(binding, vertices_, 0, sizeof(scene::Vertex));
  vao_.setFloatAttribute(positionAttribute, binding, 3,
                         static_cast<GLuint>(offsetof(scene::Vertex, position)));
  vao_.setFloatAttribute(normalAttribute, binding, 3,
                         static_cast<GLuint>(offsetof(scene::Vertex, normal)));
  vao_.setFloatAttribute(uvAttribute, binding, 2, static_cast<GLuint>(offsetof(scene::Vertex, uv)));
  vao_.setIndexBuffer(indices_);
}

void GpuMesh::draw() const {
  if (indexCount_ == 0) return;
  vao_.bind();
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indexCount_), GL_UNSIGNED_INT, nullptr);
}

const GpuMesh& GpuMeshRegistry::get(scene::MeshHandle handle, const scene::SceneAssets& assets) {
  assert(handle.index < assets.meshes.size() && "mesh handle from another SceneAssets");
  auto& meshes = meshes_[assets.id];
  if (handle.index >= meshes.size()) meshes.resize(handle.index + 1);
  auto& slot = meshes[handle.index];
  if (!slot) {
    slot = std::make_unique<GpuMesh>(assets.mesh(handle));
    ++uploads_;
  }
  return *slot;
}

bool GpuMeshRegistry::isUploaded(scene::MeshHandle handle, const scene::SceneAssets& assets) const {
  const auto found = meshes_.find(assets.id);
  return found != meshes_.end() && handle.index < found->second.size() &&
         found->second[handle.index] != nullptr;
}

}  // namespace fovea::render
