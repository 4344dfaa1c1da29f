#include "tools/bench/gbuffer_capture.hpp"

#include "engine/gpu/readback.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "engine/reference/octahedral.hpp"
#include "engine/render/collect_draws.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::tools {

ViewSetup makeViewSetup(const ChosenCamera& camera, glm::ivec2 size) {
  ViewSetup setup;
  setup.size = size;
  setup.view = glm::inverse(camera.world);
  const float aspect = static_cast<float>(size.x) / static_cast<float>(size.y);
  setup.projection =
      scene::reversedZInfinitePerspective(camera.verticalFovRad, aspect, camera.nearM);
  return setup;
}

core::Result<CapturedGBuffer> captureGBuffer(LoadedScene& loaded, const ViewSetup& setup,
                                             gpu::ShaderLibrary& shaders,
                                             graph::Executor& executor) {
  render::GpuSceneCache gpuScene;
  auto draws = render::uploadDraws(
      render::collectGBufferDraws(loaded.world, loaded.assets, setup.projection * setup.view,
                                  loaded.textured),
      loaded.assets, gpuScene);
  if (!draws) return std::unexpected(draws.error());
  graph::RenderGraph frame(setup.size);
  auto gbuffer = passes::addGBufferPass(frame, shaders, {*draws, setup.view, setup.projection});
  if (!gbuffer) return std::unexpected(gbuffer.error());
  frame.markOutput(gbuffer->depth);
  frame.markOutput(gbuffer->normals);
  if (auto compiled = frame.compile(executor.limits()); !compiled)
    return std::unexpected(compiled.error());
  if (auto executed = frame.execute(executor); !executed) return std::unexpected(executed.error());
  CapturedGBuffer out;
  out.size = setup.size;
  out.depth = frame.outputTexture(gbuffer->depth).readFloats();
  const auto encoded = frame.outputTexture(gbuffer->normals).readFloats();
  out.encodedNormals.resize(out.depth.size());
  out.normals.resize(out.depth.size());
  for (std::size_t i = 0; i < out.normals.size(); ++i) {
    out.encodedNormals[i] = {encoded[2 * i], encoded[2 * i + 1]};
    out.normals[i] = reference::octahedralDecode(out.encodedNormals[i]);
  }
  return out;
}

core::Result<reference::RayScene> viewSpaceRayScene(LoadedScene& loaded, const glm::mat4& view) {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  loaded.world.view<scene::MeshRenderer, scene::Transform>().each(
      [&](const scene::MeshRenderer& renderer, const scene::Transform& transform) {
        const scene::MeshData& mesh = loaded.assets.mesh(renderer.mesh);
        const glm::mat4 toView = view * transform.world;
        const auto base = static_cast<std::uint32_t>(positions.size());
        for (const auto& v : mesh.vertices)
          positions.push_back(glm::vec3(toView * glm::vec4(v.position, 1.0f)));
        for (std::uint32_t i : mesh.indices) indices.push_back(base + i);
      });
  return reference::RayScene::build(positions, indices);
}

std::vector<float> flipRows(std::span<const float> values, int width, int height) {
  std::vector<float> out(values.begin(),
                         values.begin() + static_cast<std::ptrdiff_t>(width) * height);
  gpu::flipRows(std::as_writable_bytes(std::span(out)),
                static_cast<std::size_t>(width) * sizeof(float));
  return out;
}

std::vector<float> toFloats(std::span<const double> values) {
  return {values.begin(), values.end()};
}

}  // namespace fovea::tools
