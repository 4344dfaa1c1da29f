// ao_error: where SSAO's error against ray-traced AO comes from
// (docs/ssao.md "Where SSAO's error comes from"). For each scene and camera
// it captures the G-buffer and computes, on the CPU:
//   - ray-traced AO (Embree, reference::raytraceAo),
//   - height-field AO with the same rays (reference::heightfieldAo): the
//     depth buffer's own surface, nothing hidden — the screen-space limit —
//     solid behind (∞ thick) and 0.5 m thick,
//   - the SSAO reference (shaders/ssao.frag's twin), raw and bilaterally
//     blurred as the GPU chain does, and each ablation of its choices
//     (reference::SsaoAblation, biases), blurred;
// and prints markdown tables of RMSE and mean bias (mean(x) − mean(ref))
// over non-sky pixels: per view and pooled over a scene's views. Progress
// goes to stderr, one line per step. Not a ctest test at full size (minutes
// per view); the smoke test runs one tiny view.
//
//   ao_error [--size=WxH] [--rays=N] [--scene=FILE]... [--cameras=N]
//            [--threads=N] [--thickness=M]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/ao/view_position.hpp"
#include "engine/core/parallel.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/executor.hpp"
#include "engine/reference/ao_raytrace.hpp"
#include "engine/reference/bilateral_blur_reference.hpp"
#include "engine/reference/gtao_reference.hpp"
#include "engine/reference/heightfield_ao.hpp"
#include "engine/reference/ssao_reference.hpp"
#include "tools/bench/camera_choice.hpp"
#include "tools/bench/gbuffer_capture.hpp"

namespace {

using namespace fovea;

struct Options {
  glm::ivec2 size{1280, 720};
  double thicknessM = 0.5;  // the finite-thickness height field's
  int rays = 256;
  int cameras = 3;  // the first N of each scene (fewer where it has fewer)
  int threads = 0;
  std::vector<std::string> scenes;
};

struct Variant {
  std::string name;
  reference::SsaoReferenceSettings settings;
  bool blurred = true;
  // Set: the horizon-based estimator's CPU reference instead of SSAO's.
  std::optional<reference::GtaoReferenceSettings> gtao;
};

// The estimator as the GPU runs it, then one choice changed per row.
std::vector<Variant> variants() {
  using reference::SsaoSampleLength;
  const reference::SsaoReferenceSettings today;
  std::vector<Variant> v;
  const auto add = [&](std::string name, auto change, bool blurred = true) {
    reference::SsaoReferenceSettings s = today;
    change(s);
    v.push_back({std::move(name), s, blurred, std::nullopt});
  };
  add("SSAO-32 (today)", [](auto&) {});
  add(
      "SSAO-32 raw (no blur)", [](auto&) {}, false);
  add("bias 0.02 m, no depth term", [](auto& s) { s.biasDepthFactor = 0.0; });
  add("no bias", [](auto& s) { s.biasM = s.biasDepthFactor = 0.0; });
  add("lengths uniform in volume",
      [](auto& s) { s.ablation.length = SsaoSampleLength::uniformVolume; });
  add("lengths = radius", [](auto& s) { s.ablation.length = SsaoSampleLength::radius; });
  add("no range check", [](auto& s) { s.ablation.rangeCheck = false; });
  add("texel centre depth (no tangent plane)", [](auto& s) { s.ablation.tangentPlane = false; });
  add("skip sample 0 (samples 1-32)", [](auto& s) { s.ablation.firstSample = 1; });
  add("whole hemisphere (z >= 0)", [](auto& s) { s.ablation.minElevationZ = 0.0; });
  add("64 samples", [](auto& s) { s.sampleCount = 64; });
  // The defects fixed together, then also the two choices the solid height
  // field's model disagrees with (SSAO's finite thickness, its elevation band).
  add("no bias + lengths = radius + skip sample 0", [](auto& s) {
    s.biasM = s.biasDepthFactor = 0.0;
    s.ablation.length = SsaoSampleLength::radius;
    s.ablation.firstSample = 1;
  });
  add("... + whole hemisphere + no range check", [](auto& s) {
    s.biasM = s.biasDepthFactor = 0.0;
    s.ablation.length = SsaoSampleLength::radius;
    s.ablation.firstSample = 1;
    s.ablation.minElevationZ = 0.0;
    s.ablation.rangeCheck = false;
  });
  // The horizon-based estimator (docs/ssao.md "Horizon-based AO") at its
  // defaults, then its falloff and thickness blend varied.
  const auto addGtao = [&](std::string name, auto change) {
    reference::GtaoReferenceSettings s;
    change(s);
    v.push_back({std::move(name), today, true, s});
  };
  addGtao("GTAO-32 (defaults)", [](auto&) {});
  addGtao("GTAO-64", [](auto& s) { s.sampleCount = 64; });
  addGtao("GTAO 2 slices x 4 steps", [](auto& s) {
    s.slices = 2;
    s.stepsPerSide = 4;
  });
  addGtao("GTAO 2 slices x 6 steps", [](auto& s) {
    s.slices = 2;
    s.stepsPerSide = 6;
  });
  addGtao("GTAO-32 hard falloff", [](auto& s) { s.falloffFraction = 0.0; });
  addGtao("GTAO-32 falloff 0.5", [](auto& s) { s.falloffFraction = 0.5; });
  addGtao("GTAO-32 front only (thickness 0)", [](auto& s) { s.thicknessM = 0.0; });
  addGtao("GTAO-32 thickness 1 m", [](auto& s) { s.thicknessM = 1.0; });
  addGtao("GTAO-32 hard falloff, thickness 1 m", [](auto& s) {
    s.falloffFraction = 0.0;
    s.thicknessM = 1.0;
  });
  for (double b : {0.1, 0.25, 0.5})
    addGtao("GTAO-32 thickness blend " + std::to_string(b).substr(0, 4),
            [b](auto& s) { s.thicknessBlend = b; });
  return v;
}

// Sums over a view's (or a scene's) non-sky pixels, for RMSE and bias.
struct ErrorSums {
  double squared = 0.0, difference = 0.0;
  std::size_t pixels = 0;
  void add(const std::vector<double>& x, const std::vector<double>& ref,
           const std::vector<bool>& surface) {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (surface[i]) {
        const double d = x[i] - ref[i];
        squared += d * d;
        difference += d;
        ++pixels;
      }
  }
  double rmse() const { return pixels ? std::sqrt(squared / pixels) : 0.0; }
  double bias() const { return pixels ? difference / pixels : 0.0; }
};

double meanOver(const std::vector<double>& x, const std::vector<bool>& surface) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (surface[i]) {
      sum += x[i];
      ++n;
    }
  return n ? sum / n : 1.0;
}

// Against ray-traced AO, the solid height field and the thick one.
struct ThreeSums {
  ErrorSums traced, solid, thick;
  void merge(const ThreeSums& o) {
    for (auto [a, b] : {std::pair{&traced, &o.traced}, {&solid, &o.solid}, {&thick, &o.thick}}) {
      a->squared += b->squared;
      a->difference += b->difference;
      a->pixels += b->pixels;
    }
  }
};

// One view's (or a scene's pooled) errors: columns of the tables.
struct ViewErrors {
  std::string label;
  double meanTraced = 0.0, meanSolid = 0.0, meanThick = 0.0;
  std::size_t pixels = 0;
  ThreeSums solid, thick;  // the height fields against the others (solid.solid unused)
  std::vector<ThreeSums> variants;
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool measureView(const Options& o, tools::LoadedScene& loaded, std::size_t camera,
                 gpu::ShaderLibrary& shaders, graph::Executor& executor,
                 const std::vector<Variant>& vs, ViewErrors& e) {
  const auto start = std::chrono::steady_clock::now();
  const tools::ViewSetup setup = tools::makeViewSetup(tools::sceneCamera(loaded, camera), o.size);
  auto g = tools::captureGBuffer(loaded, setup, shaders, executor);
  if (!g) {
    std::fprintf(stderr, "%s\n", g.error().message.c_str());
    return false;
  }
  auto rayScene = tools::viewSpaceRayScene(loaded, setup.view);
  if (!rayScene) {
    std::fprintf(stderr, "%s\n", rayScene.error().message.c_str());
    return false;
  }
  const reference::SsaoReferenceSettings today;
  reference::AoRaytraceSettings rays;
  rays.radiusM = today.radiusM;
  rays.raysPerPixel = o.rays;
  rays.threads = o.threads;
  auto traced = reference::raytraceAo(*rayScene, g->view(), setup.projection, rays);
  if (!traced) {
    std::fprintf(stderr, "%s\n", traced.error().message.c_str());
    return false;
  }
  const double tracedSec = secondsSince(start);
  auto heightfield =
      reference::heightfieldAo(g->view(), setup.projection, reference::HeightfieldAoSettings(rays));
  reference::HeightfieldAoSettings thickSettings(rays);
  thickSettings.thicknessM = o.thicknessM;
  auto thick = heightfield ? reference::heightfieldAo(g->view(), setup.projection, thickSettings)
                           : heightfield;
  if (!heightfield || !thick) {
    std::fprintf(stderr, "%s\n", (heightfield ? thick : heightfield).error().message.c_str());
    return false;
  }
  const double heightfieldSec = secondsSince(start) - tracedSec;

  const auto kernel = *ao::ssaoKernel(ao::maxSsaoKernelSize);
  const ao::SsaoNoise noise = ao::ssaoRotationNoise();
  std::vector<std::vector<double>> results(vs.size());
  std::vector<std::string> failures(vs.size());
  const int threads = o.threads > 0 ? o.threads : core::hardwareThreads();
  core::parallelFor(vs.size(), threads, [&](std::size_t i) {
    auto raw = vs[i].gtao ? reference::gtaoReference(g->view(), setup.projection, *vs[i].gtao)
                          : reference::ssaoReference(g->view(), setup.projection, kernel, noise,
                                                     vs[i].settings);
    if (!raw) {
      failures[i] = raw.error().message;
      return;
    }
    if (!vs[i].blurred) {
      results[i] = std::move(*raw);
      return;
    }
    auto blurred = reference::bilateralBlurReference(g->view(), setup.projection, *raw, {});
    if (!blurred) {
      failures[i] = blurred.error().message;
      return;
    }
    results[i] = std::move(*blurred);
  });
  for (const std::string& f : failures)
    if (!f.empty()) {
      std::fprintf(stderr, "%s\n", f.c_str());
      return false;
    }

  std::vector<bool> surface(g->depth.size());
  for (std::size_t i = 0; i < surface.size(); ++i) surface[i] = !ao::isSkyDepth(g->depth[i]);
  e.label = loaded.name + " cam " + std::to_string(camera);
  e.meanTraced = meanOver(*traced, surface);
  e.meanSolid = meanOver(*heightfield, surface);
  e.meanThick = meanOver(*thick, surface);
  const auto against = [&](const std::vector<double>& x) {
    ThreeSums t;
    t.traced.add(x, *traced, surface);
    t.solid.add(x, *heightfield, surface);
    t.thick.add(x, *thick, surface);
    return t;
  };
  e.solid = against(*heightfield);
  e.thick = against(*thick);
  for (const std::vector<double>& r : results) e.variants.push_back(against(r));
  e.pixels = e.solid.traced.pixels;
  std::fprintf(stderr,
               "ao_error: %s %dx%d, %d rays: ray-traced %.1f s, height fields (solid, thick) "
               "%.1f s, %zu SSAO variants %.1f s\n",
               e.label.c_str(), o.size.x, o.size.y, o.rays, tracedSec, heightfieldSec, vs.size(),
               secondsSince(start) - tracedSec - heightfieldSec);
  return true;
}

// Pools a scene's views: RMSE over all their pixels, means weighted by pixels.
ViewErrors pooled(const std::string& label, const std::vector<ViewErrors>& views) {
  ViewErrors p;
  p.label = label + " (all cameras)";
  for (const ViewErrors& v : views) {
    p.meanTraced += v.meanTraced * static_cast<double>(v.pixels);
    p.meanSolid += v.meanSolid * static_cast<double>(v.pixels);
    p.meanThick += v.meanThick * static_cast<double>(v.pixels);
    p.pixels += v.pixels;
    p.solid.merge(v.solid);
    p.thick.merge(v.thick);
    p.variants.resize(v.variants.size());
    for (std::size_t i = 0; i < v.variants.size(); ++i) p.variants[i].merge(v.variants[i]);
  }
  if (p.pixels) {
    p.meanTraced /= static_cast<double>(p.pixels);
    p.meanSolid /= static_cast<double>(p.pixels);
    p.meanThick /= static_cast<double>(p.pixels);
  }
  return p;
}

std::string cell(const ErrorSums& e) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3f / %+.3f", e.rmse(), e.bias());
  return text;
}

void printTables(const Options& o, const std::vector<Variant>& vs,
                 const std::vector<ViewErrors>& rows) {
  std::printf(
      "%dx%d, %d rays per pixel (ray-traced and height fields share them); height field "
      "solid behind (HF) and %.2g m thick (HF-thick); SSAO-32 blurred unless marked raw. "
      "Cells: RMSE / bias (mean(x) - mean(ref)) over non-sky pixels.\n\n",
      o.size.x, o.size.y, o.rays, o.thicknessM);
  std::printf(
      "| view | mean AO: ray-traced | HF | HF-thick | SSAO-32 | HF vs ray-traced | "
      "HF-thick vs ray-traced | SSAO-32 vs ray-traced | SSAO-32 vs HF | SSAO-32 vs "
      "HF-thick |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const ViewErrors& r : rows) {
    const ThreeSums& ssao = r.variants[0];
    std::printf("| %s | %.3f | %.3f | %.3f | %.3f | %s | %s | %s | %s | %s |\n", r.label.c_str(),
                r.meanTraced, r.meanSolid, r.meanThick, r.meanTraced + ssao.traced.bias(),
                cell(r.solid.traced).c_str(), cell(r.thick.traced).c_str(),
                cell(ssao.traced).c_str(), cell(ssao.solid).c_str(), cell(ssao.thick).c_str());
  }
  std::printf(
      "\nEach variant (one choice of SSAO-32 changed) against HF, RMSE / bias:\n\n"
      "| variant |");
  for (const ViewErrors& r : rows) std::printf(" %s |", r.label.c_str());
  std::printf("\n|---|");
  for (std::size_t i = 0; i < rows.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (std::size_t v = 0; v < vs.size(); ++v) {
    std::printf("| %s |", vs[v].name.c_str());
    for (const ViewErrors& r : rows) std::printf(" %s |", cell(r.variants[v].solid).c_str());
    std::printf("\n");
  }
  std::printf(
      "\nThe same variants per scene (all cameras pooled where there are several) "
      "against HF, HF-thick and ray-traced AO:\n\n| variant |");
  // Pooled rows, or every row where no scene has several views.
  std::vector<const ViewErrors*> scenes;
  for (const ViewErrors& r : rows)
    if (r.label.find("(all cameras)") != std::string::npos) scenes.push_back(&r);
  if (scenes.empty())
    for (const ViewErrors& r : rows) scenes.push_back(&r);
  for (const ViewErrors* r : scenes)
    std::printf(" %s vs HF | vs HF-thick | vs ray-traced |", r->label.c_str());
  std::printf("\n|---|");
  for (std::size_t i = 0; i < scenes.size(); ++i) std::printf("---|---|---|");
  std::printf("\n");
  for (std::size_t v = 0; v < vs.size(); ++v) {
    std::printf("| %s |", vs[v].name.c_str());
    for (const ViewErrors* r : scenes)
      std::printf(" %s | %s | %s |", cell(r->variants[v].solid).c_str(),
                  cell(r->variants[v].thick).c_str(), cell(r->variants[v].traced).c_str());
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    int w = 0, h = 0;
    if (std::sscanf(arg.c_str(), "--size=%dx%d", &w, &h) == 2 && w > 0 && h > 0) {
      o.size = {w, h};
    } else if (arg.rfind("--rays=", 0) == 0 && std::atoi(arg.c_str() + 7) > 0) {
      o.rays = std::atoi(arg.c_str() + 7);
    } else if (arg.rfind("--cameras=", 0) == 0 && std::atoi(arg.c_str() + 10) > 0) {
      o.cameras = std::atoi(arg.c_str() + 10);
    } else if (arg.rfind("--threads=", 0) == 0 && std::atoi(arg.c_str() + 10) > 0) {
      o.threads = std::atoi(arg.c_str() + 10);
    } else if (arg.rfind("--thickness=", 0) == 0 && std::atof(arg.c_str() + 12) > 0.0) {
      o.thicknessM = std::atof(arg.c_str() + 12);
    } else if (arg.rfind("--scene=", 0) == 0) {
      o.scenes.push_back(arg.substr(8));
    } else {
      std::fprintf(stderr,
                   "usage: ao_error [--size=WxH] [--rays=N] [--scene=FILE]... [--cameras=N] "
                   "[--threads=N] [--thickness=M]\n");
      return 2;
    }
  }
  if (o.scenes.empty()) o.scenes = {"cathedral.json", "dragon_box.json"};
  auto context = gpu::createHeadlessContext({.debugContext = false});
  if (!context) {
    std::fprintf(stderr, "%s\n", context.error().message.c_str());
    return 1;
  }
  gpu::ShaderLibrary shaders;
  graph::Executor executor((*context)->info());
  const std::vector<Variant> vs = variants();
  std::vector<ViewErrors> rows;
  for (const std::string& sceneFile : o.scenes) {
    scene::LoadedScene loaded;
    if (auto ok =
            scene::loadScene(std::filesystem::path(FOVEA_SOURCE_DIR) / "assets/scenes" / sceneFile,
                             FOVEA_BINARY_DIR, loaded);
        !ok) {
      std::fprintf(stderr, "%s\n", ok.error().message.c_str());
      return 1;
    }
    std::vector<ViewErrors> views;
    const std::size_t cameras =
        std::min(loaded.cameras.size(), static_cast<std::size_t>(o.cameras));
    if (cameras == 0) {
      std::fprintf(stderr, "%s has no camera\n", loaded.name.c_str());
      return 1;
    }
    for (std::size_t c = 0; c < cameras; ++c) {
      ViewErrors e;
      if (!measureView(o, loaded, c, shaders, executor, vs, e)) return 1;
      views.push_back(std::move(e));
    }
    rows.insert(rows.end(), views.begin(), views.end());
    if (views.size() > 1) rows.push_back(pooled(loaded.name, views));
    if (&sceneFile != &o.scenes.back()) {  // so far, in case a long run is cut short
      printTables(o, vs, rows);
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  printTables(o, vs, rows);
  return 0;
}
