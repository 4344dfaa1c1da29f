// lighting_cost: what the deferred lighting pass costs in the cathedral with
// every candle lit (the scene as loaded: the game puts candles out, the
// .glb has them burning), with tiled light culling (the cull pass and the
// lighting pass together) and without, against the full-32 SSAO pass of
// the same frames; and the shader's data paths (passes::LightingPaths) from
// the first tiled version to the default one step at a time. The variants
// are interleaved frame by frame in one process; each figure is the median
// of --frames frames, in the executor's timing mode (fenced on llvmpipe).
// Not a ctest test: timings are never asserted.
//
//   lighting_cost [--size=WxH] [--frames=N] [--camera=I|all] [--tiles=8,16,32]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/gpu/context.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/timer.hpp"
#include "engine/graph/executor.hpp"
#include "engine/graph/pass_kind.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "engine/render/frame_lists.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/scene_file.hpp"
#include "engine/scene/transform.hpp"

namespace {

using namespace fovea;

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

struct Variant {
  std::string name;
  passes::LightCulling culling;
  int tileSizePx = 16;
  passes::LightingPaths paths = passes::LightingPaths::baseline();
  std::vector<double> lightingMs{}, ssaoMs{}, cullMs{};
  double maxDiffVsUnculled = 0.0;  // the lit image of the last frame against unculled's
  double meanListed = 0.0;         // lights per tile with geometry
};

int run(glm::ivec2 size, int frames, int onlyCamera, const std::vector<int>& tileSizes) {
  auto context = gpu::createHeadlessContext();
  if (!context) {
    std::fprintf(stderr, "%s\n", context.error().message.c_str());
    return 1;
  }
  scene::LoadedScene loaded;
  if (auto ok = scene::loadScene(std::string(FOVEA_SOURCE_DIR) + "/assets/scenes/cathedral.json",
                                 FOVEA_BUILD_DIR, loaded);
      !ok) {
    std::fprintf(stderr, "%s\n", ok.error().message.c_str());
    return 1;
  }
  gpu::ShaderLibrary shaders;
  graph::Executor executor((*context)->info());
  std::printf(
      "lighting_cost: cathedral %dx%d, all candles lit, full-32 SSAO, median of %d frames, "
      "timing mode %s\n",
      size.x, size.y, frames, gpu::timingModeName(executor.timer().mode()));
  for (std::size_t c = 0; c < loaded.cameras.size(); ++c) {
    if (onlyCamera >= 0 && static_cast<std::size_t>(onlyCamera) != c) continue;
    const ecs::Entity camera = loaded.cameras[c];
    const auto& lens = loaded.world.get<scene::Camera>(camera);
    const glm::mat4 view = glm::inverse(loaded.world.get<scene::Transform>(camera).world);
    const glm::mat4 projection = scene::reversedZInfinitePerspective(
        lens.verticalFovRad, float(size.x) / float(size.y), lens.nearM);
    render::GpuSceneCache cache;
    auto lists = render::collectFrameLists(loaded.world, loaded.assets, cache, view, projection,
                                           loaded.textured);
    if (!lists) {
      std::fprintf(stderr, "%s\n", lists.error().message.c_str());
      return 1;
    }
    // The baseline paths (lights and lists in SSBOs, the cone code always
    // compiled: the first tiled version), then the new paths one step at a
    // time at 16 px tiles; the last, "tiled 16 fast", is the default.
    using passes::LightCulling;
    using passes::LightingPaths;
    std::vector<Variant> variants{{.name = "unculled", .culling = LightCulling::none}};
    for (int tile : tileSizes)
      variants.push_back({.name = "tiled " + std::to_string(tile),
                          .culling = LightCulling::tiled,
                          .tileSizePx = tile});
    // The first tiled version at 16 px tiles (the default), else at the last size asked for.
    std::size_t baselineTiled = variants.size() - 1;
    for (std::size_t v = 1; v < variants.size(); ++v)
      if (variants[v].tileSizePx == 16) baselineTiled = v;
    LightingPaths step = LightingPaths::baseline();
    step.spotCodeOnlyForSpots = true;
    variants.push_back({.name = "  no cone code", .culling = LightCulling::tiled, .paths = step});
    step.uniformBlock = true;
    variants.push_back({.name = "  + light UBO", .culling = LightCulling::tiled, .paths = step});
    step.tileListTexture = true;
    variants.push_back({.name = "  + list texture", .culling = LightCulling::tiled, .paths = step});
    variants.push_back(
        {.name = "  + do-while loops", .culling = LightCulling::tiled, .paths = LightingPaths{}});
    variants.push_back({.name = "unculled fast", .culling = LightCulling::none, .paths = {}});
    std::vector<float> unculledLit;  // variants[0]'s lit image, last frame
    // Two warm-up rounds (shader compiles, pool), then the measured ones, interleaved.
    for (int round = 0; round < frames + 2; ++round) {
      for (Variant& variant : variants) {
        passes::DeferredFrameSettings settings;
        settings.ao.mode = passes::AoMode::full;  // Nmax = 32 at every pixel
        settings.lighting.specular = loaded.specular;
        settings.lighting.lightCulling = variant.culling;
        settings.lighting.culling.tileSizePx = variant.tileSizePx;
        settings.lighting.paths = variant.paths;
        settings.display = foveation::DisplayGeometry::paper().withRenderSize(size);
        graph::RenderGraph graph(size);
        auto frame = passes::addDeferredFrame(graph, shaders, {lists->draws, view, projection},
                                              lists->lights, settings);
        if (!frame) {
          std::fprintf(stderr, "%s\n", frame.error().message.c_str());
          return 1;
        }
        graph.markOutput(frame->display);
        if (frame->lightTiles.counts.valid()) graph.markOutput(frame->lightTiles.counts);
        graph.markOutput(frame->lit);
        if (auto ok = graph.compile(executor.limits()); !ok) {
          std::fprintf(stderr, "%s\n", ok.error().message.c_str());
          return 1;
        }
        if (auto ok = graph.execute(executor); !ok) {
          std::fprintf(stderr, "%s\n", ok.error().message.c_str());
          return 1;
        }
        glFinish();
        if (round < 2) continue;
        if (round == frames + 1) {  // the last frame: the images must not differ
          const auto lit = graph.outputTexture(frame->lit).readFloats();
          if (unculledLit.empty()) unculledLit = lit;
          for (std::size_t i = 0; i < lit.size() && i < unculledLit.size(); ++i)
            variant.maxDiffVsUnculled =
                std::max(variant.maxDiffVsUnculled, double(std::abs(lit[i] - unculledLit[i])));
        }
        if (frame->lightTiles.counts.valid()) {
          const auto bytes = graph.outputTexture(frame->lightTiles.counts).readBytes();
          std::vector<std::uint32_t> counts(bytes.size() / 4);
          std::memcpy(counts.data(), bytes.data(), counts.size() * 4);
          double sum = 0.0;
          int lit = 0;
          for (std::uint32_t n : counts) {
            if (n == 0u) continue;
            sum += n == passes::tileLightsOverflow ? double(lists->lights.points.size()) : n;
            ++lit;
          }
          variant.meanListed = lit ? sum / lit : 0.0;
        }
        const gpu::FrameTimings& t = executor.timings();
        // By kind tag (graph/pass_kind.hpp), not by pass name.
        const double cull = graph::passKindMs(t, {graph::PassKind::lightCulling}).value_or(0.0);
        variant.cullMs.push_back(cull);
        variant.lightingMs.push_back(
            graph::passKindMs(t, {graph::PassKind::lighting}).value_or(0.0) + cull);
        variant.ssaoMs.push_back(passes::aoEstimatorMs(t).value_or(0.0));
      }
    }
    std::printf("camera %zu (%zu point lights):\n", c, lists->lights.points.size());
    const double unculled = median(variants[0].lightingMs);
    const double oldTiled = median(variants[baselineTiled].lightingMs);
    std::printf("  (the first tiled version: %s)\n", variants[baselineTiled].name.c_str());
    for (const Variant& variant : variants) {
      const double lighting = median(variant.lightingMs), ssao = median(variant.ssaoMs);
      std::printf(
          "  %-18s lighting %7.2f ms (cull %5.2f ms): %.3f of unculled, %.3f of the first tiled, "
          "%.3f of the full-32 SSAO pass (%.2f ms); %.1f lights per tile with geometry; lit image "
          "max |diff| %.3g vs unculled\n",
          variant.name.c_str(), lighting, median(variant.cullMs), lighting / unculled,
          lighting / oldTiled, lighting / ssao, ssao,
          variant.culling == passes::LightCulling::none ? double(lists->lights.points.size())
                                                        : variant.meanListed,
          variant.maxDiffVsUnculled);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  glm::ivec2 size(1280, 720);
  int frames = 7, camera = 0;
  std::vector<int> tiles{16};
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (std::strncmp(a, "--size=", 7) == 0 && std::sscanf(a + 7, "%dx%d", &size.x, &size.y) == 2) {
    } else if (std::strncmp(a, "--frames=", 9) == 0) {
      frames = std::max(1, std::atoi(a + 9));
    } else if (std::strcmp(a, "--camera=all") == 0) {
      camera = -1;
    } else if (std::strncmp(a, "--camera=", 9) == 0) {
      camera = std::atoi(a + 9);
    } else if (std::strncmp(a, "--tiles=", 8) == 0) {
      tiles.clear();
      for (const char* p = a + 8; *p;) {
        tiles.push_back(std::atoi(p));
        while (*p && *p != ',') ++p;
        if (*p == ',') ++p;
      }
    } else {
      std::fprintf(stderr,
                   "usage: lighting_cost [--size=WxH] [--frames=N] [--camera=I|all] "
                   "[--tiles=8,16,32]\n");
      return 2;
    }
  }
  return run(size, frames, camera, tiles);
}
