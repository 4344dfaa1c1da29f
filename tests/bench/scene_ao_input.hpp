#pragma once
// What the pass-cost programs (blur_cost, ao_cost) time their passes on: a
// bench scene's camera-0 G-buffer, captured as the bench captures it, and
// the decoded AO input made from it.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "engine/passes/ao_input.hpp"
#include "tests/bench/one_pass_graph.hpp"
#include "tools/bench/camera_choice.hpp"
#include "tools/bench/gbuffer_capture.hpp"

namespace fovea::bench {

struct SceneAoInput {
  std::string name;  // the scene's
  glm::mat4 projection{1.0f};
  std::unique_ptr<gpu::Texture2D> depth, normals, aoInput;
};

// `sceneFile` under assets/scenes; errors are printed.
inline std::optional<SceneAoInput> prepareSceneAoInput(const std::string& sceneFile,
                                                       glm::ivec2 size, gpu::ShaderLibrary& shaders,
                                                       graph::Executor& executor) {
  scene::LoadedScene loaded;
  if (auto ok =
          scene::loadScene(std::filesystem::path(FOVEA_SOURCE_DIR) / "assets/scenes" / sceneFile,
                           FOVEA_BINARY_DIR, loaded);
      !ok) {
    std::fprintf(stderr, "%s\n", ok.error().message.c_str());
    return std::nullopt;
  }
  const tools::ViewSetup setup = tools::makeViewSetup(tools::sceneCamera(loaded, 0), size);
  auto g = tools::captureGBuffer(loaded, setup, shaders, executor);
  if (!g) {
    std::fprintf(stderr, "%s\n", g.error().message.c_str());
    return std::nullopt;
  }
  SceneAoInput in{loaded.name, setup.projection,
                  makeTexture("depth", size, gpu::TextureFormat::depth32f),
                  makeTexture("normals", size, gpu::TextureFormat::rg16f),
                  makeTexture("ao input", size, gpu::TextureFormat::rgba32f)};
  if (!in.depth || !in.normals || !in.aoInput) return std::nullopt;
  in.depth->upload(std::as_bytes(std::span(g->depth)));
  in.normals->upload(std::as_bytes(std::span(g->encodedNormals)));
  const bool decoded = runGraph(
      executor, size,
      [&](graph::RenderGraph& graph) {
        return passes::addAoInputPass(graph, shaders,
                                      {graph.importTexture("depth", *in.depth),
                                       graph.importTexture("normals", *in.normals), in.projection});
      },
      in.aoInput.get());
  if (!decoded) return std::nullopt;
  return in;
}

}  // namespace fovea::bench
