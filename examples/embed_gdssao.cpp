// embed_gdssao.cpp — GD-SSAO inside someone else's renderer, in one file.
//
// A host engine has its own G-buffer: standard GL depth (NDC z in [-1, 1],
// near 0.1, far 100) and world-space normals packed as n*0.5+0.5 in RGBA8,
// made here with plain GL calls. It imports both into a fovea render graph,
// converts them to fovea's conventions (importHostGBuffer), adds only the
// GD-SSAO node and reads the ambient occlusion back. Then it checks the
// result and prints what it found: the depth conversion, the AO's range and
// the contact shadow in the wall-floor corner, and a digest of the raw AO
// (the install test holds an installed build's digest to the build tree's).
// Built in fovea's tree it also compares the paper's hemisphere estimator
// with the CPU reference (engine/reference, which is not installed).
//
// Run: build/default/examples/embed_gdssao [--estimator hemisphere|gtao]
//      [--mode gaze|multirate|full] (headless: EGL, no window; the default
//      estimator is the engine's, ao::defaultAoEstimator; the default mode
//      gaze). multirate computes the AO on rate tiles and upsamples it: the
//      example then reads the node's AO output (there is no raw AO at the
//      render size) and the CPU reference check is left out. As an outside project against an
//      installed fovea: examples/consumer/CMakeLists.txt.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/embed_gdssao.hpp"

#ifdef FOVEA_EXAMPLE_CPU_REFERENCE  // examples/CMakeLists.txt, in fovea's build tree only
#include "engine/ao/ssao_kernel.hpp"
#include "engine/reference/octahedral.hpp"
#include "engine/reference/ssao_reference.hpp"
#endif

using namespace fovea;

constexpr int W = 200, H = 120;
constexpr float kNear = 0.1f, kFar = 100.0f;

// The host's scene: a floor (y = 0) meeting a wall (z = -3), seen by a
// perspective camera. Per pixel (GL rows, bottom first): standard depth and a
// biased world normal, as a host G-buffer would hold them.
struct HostFrame {
  glm::mat4 view, projection;
  std::vector<float> depth;               // [0, 1], 1 = nothing drawn
  std::vector<std::uint8_t> normalsRgba;  // n*0.5+0.5
  std::vector<float> floorToWallM;        // floor pixels: distance to the wall; others -1
};

HostFrame makeHostFrame() {
  HostFrame f;
  const glm::vec3 eye(0.4f, 1.0f, 1.5f);
  f.view = glm::lookAt(eye, glm::vec3(0.0f, 0.4f, -3.0f), glm::vec3(0, 1, 0));
  f.projection = glm::perspective(glm::radians(60.0f), float(W) / H, kNear, kFar);
  const glm::mat4 inverseViewProjection = glm::inverse(f.projection * f.view);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const glm::vec2 ndc((x + 0.5f) / W * 2 - 1, (y + 0.5f) / H * 2 - 1);
      glm::vec4 far = inverseViewProjection * glm::vec4(ndc, 1, 1);
      const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - eye);
      float t = 1e30f;
      glm::vec3 normal(0);
      if (dir.y < 0 && -eye.y / dir.y < t) t = -eye.y / dir.y, normal = {0, 1, 0};
      if (dir.z < 0 && (-3 - eye.z) / dir.z < t) t = (-3 - eye.z) / dir.z, normal = {0, 0, 1};
      float depth = 1.0f;
      f.floorToWallM.push_back(normal.y > 0 ? eye.z + t * dir.z + 3.0f : -1.0f);
      if (t < 1e29f) {
        const glm::vec4 clip = f.projection * f.view * glm::vec4(eye + t * dir, 1);
        depth = clip.z / clip.w * 0.5f + 0.5f;
      }
      f.depth.push_back(depth);
      for (float c : {normal.x, normal.y, normal.z, 1.0f})
        f.normalsRgba.push_back(static_cast<std::uint8_t>(std::lround((c * 0.5f + 0.5f) * 255)));
    }
  return f;
}

// Plain GL, as the host engine would do it.
GLuint hostTexture(GLenum format, int w, int h, GLenum pixelFormat, GLenum type, const void* data) {
  GLuint name = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &name);
  glTextureStorage2D(name, 1, format, w, h);
  glTextureSubImage2D(name, 0, 0, 0, w, h, pixelFormat, type, data);
  return name;
}

// FNV-1a over the AO's bytes: equal digests, bit-identical AO.
std::uint64_t digest(const std::vector<float>& values) {
  std::uint64_t hash = 14695981039346656037ull;
  for (float v : values) {
    unsigned char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ull;
  }
  return hash;
}

struct Flags {
  ao::AoEstimator estimator = ao::defaultAoEstimator;
  passes::AoMode mode = passes::AoMode::gaze;
};

// The flags: --estimator NAME (ao::readAoEstimator says what it accepts) and
// --mode gaze|multirate|full (off has nothing to check).
core::Result<Flags> readFlags(int argc, char** argv) {
  Flags flags;
  const std::string usage =
      "usage: --estimator " + ao::aoEstimatorNames("|", "|") + " --mode gaze|multirate|full";
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg != "--estimator" && arg != "--mode")
      return core::fail("unknown argument \"", arg, "\" (", usage, ")");
    if (arg == "--estimator") {
      if (i + 1 == argc)
        return core::fail("--estimator: expected ", ao::aoEstimatorNames(), ", found nothing");
      auto read = ao::readAoEstimator(argv[++i]);
      if (!read) return core::fail("--estimator: ", read.error().message);
      flags.estimator = *read;
      continue;
    }
    const std::string_view name = i + 1 < argc ? std::string_view(argv[++i]) : "";
    const auto mode = passes::parseAoMode(name);
    if (!mode || *mode == passes::AoMode::off)
      return core::fail("--mode: expected gaze, multirate or full, found \"", name, "\"");
    flags.mode = *mode;
  }
  return flags;
}

int main(int argc, char** argv) {
  const auto flags = readFlags(argc, argv);
  if (!flags) return std::fprintf(stderr, "embed_gdssao: %s\n", flags.error().message.c_str()), 2;
  auto context = gpu::createHeadlessContext();
  if (!context) return std::fprintf(stderr, "%s\n", context.error().message.c_str()), 1;
  gpu::enableDebugOutput();

  const HostFrame host = makeHostFrame();
  const GLuint hostDepth =
      hostTexture(GL_DEPTH_COMPONENT32F, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, host.depth.data());
  const GLuint hostNormals =
      hostTexture(GL_RGBA8, W, H, GL_RGBA, GL_UNSIGNED_BYTE, host.normalsRgba.data());
  const auto depthTexture =
      gpu::Texture2D::borrow(hostDepth, "host depth", {W, H, gpu::TextureFormat::depth32f});
  const auto normalTexture =
      gpu::Texture2D::borrow(hostNormals, "host normals", {W, H, gpu::TextureFormat::rgba8});

  // The graph: import, convert, GD-SSAO. The gaze sits on the wall-floor edge.
  gpu::ShaderLibrary shaders;
  graph::Executor executor((*context)->info());
  graph::RenderGraph graph({W, H});
  passes::HostGBuffer gbuffer;
  gbuffer.depth = graph.importTexture("host depth", depthTexture);
  gbuffer.normals = graph.importTexture("host normals", normalTexture);
  gbuffer.depthConvention = passes::HostDepth::standardGl;
  gbuffer.normalEncoding = passes::HostNormals::biasedUnorm;
  gbuffer.hostProjection = host.projection;
  gbuffer.nearM = kNear;
  gbuffer.farM = kFar;
  gbuffer.worldToView = glm::mat3(host.view);
  auto imported = passes::importHostGBuffer(graph, shaders, gbuffer);
  if (!imported) return std::fprintf(stderr, "%s\n", imported.error().message.c_str()), 1;

  // A display whose pixels span 1/60 degree, so the white spot is a part of the picture.
  const auto display = *foveation::DisplayGeometry::make(20.0, 12.0, 344.0, {W, H}, {W, H});
  passes::GdSsaoSettings settings;        // N 2..32, s 1
  settings.mode = flags->mode;            // gaze (the paper's GD-SSAO), multirate or full
  settings.blur = false;                  // compare the raw AO with the reference
  settings.estimator = flags->estimator;  // hemisphere (the paper's) or gtao (horizon-based)
  // A fixed gaze; a host with an eye tracker passes gaze::GazeTracker::update(now) here.
  const foveation::FoveaGaze gaze{.positionPx = {120.0, 70.0}, .valid = true};
  auto ao = passes::addGdSsaoPass(graph, shaders,
                                  {.depth = imported->depth,
                                   .normals = imported->normals,
                                   .projection = imported->projection,
                                   .gaze = gaze,
                                   .display = display},
                                  settings);
  if (!ao) return std::fprintf(stderr, "%s\n", ao.error().message.c_str()), 1;
  // On rate grids there is no raw AO at the render size: the node's output
  // (here unblurred, upsampled) is what the host reads.
  const bool onRateGrids = !ao->aoRaw.valid();
  const graph::Texture aoRead = onRateGrids ? ao->ao : ao->aoRaw;
  graph.markOutput(aoRead);
  graph.markOutput(imported->depth);
  graph.markOutput(imported->normals);
  if (auto ok = graph.compile(executor.limits()); !ok)
    return std::fprintf(stderr, "%s\n", ok.error().message.c_str()), 1;
  if (auto ok = graph.execute(executor); !ok)
    return std::fprintf(stderr, "%s\n", ok.error().message.c_str()), 1;

  // Read back: AO, and the converted G-buffer the SSAO saw.
  const std::vector<float> gpuAo = graph.outputTexture(aoRead).readFloats();
  const std::vector<float> depth = graph.outputTexture(imported->depth).readFloats();

  // 1. The conversion: reversed depth = near / distance along -z.
  double worstDepth = 0.0;
  for (int i = 0; i < W * H; ++i) {
    if (host.depth[size_t(i)] >= 1.0f) continue;
    const double ndcZ = 2.0 * host.depth[size_t(i)] - 1.0;
    const double distance = 2.0 * kNear * kFar / ((kFar + kNear) - ndcZ * (kFar - kNear));
    worstDepth =
        std::max(worstDepth, std::abs(depth[size_t(i)] - kNear / distance) / (kNear / distance));
  }

  // 2. The AO, for both estimators: within [0, 1] at every pixel, and the
  // contact shadow: the floor within 0.3 m of the wall darker than the floor
  // 1.5 m or more from it.
  // Full mode has no gaze budget: Nmax everywhere.
  const auto counts = foveation::sampleCountMap(
      ao->effectiveMode == passes::AoMode::full ? foveation::uniformSampleBudget(32) : ao->budget,
      W, H);  // rows top-down
  std::vector<int> glRowCounts(counts.size());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      glRowCounts[size_t(y * W + x)] = counts[size_t((H - 1 - y) * W + x)];
  double sumSamples = 0.0, sumAo = 0.0, corner = 0.0, open = 0.0;
  int outOfRange = 0, cornerCount = 0, openCount = 0;
  for (size_t i = 0; i < gpuAo.size(); ++i) {
    sumSamples += glRowCounts[i];
    sumAo += gpuAo[i];
    if (!(gpuAo[i] >= 0.0f && gpuAo[i] <= 1.0f)) ++outOfRange;  // (or NaN)
    const float toWall = host.floorToWallM[i];
    if (toWall >= 0.0f && toWall < 0.3f) corner += gpuAo[i], ++cornerCount;
    if (toWall > 1.5f) open += gpuAo[i], ++openCount;
  }
  const double meanAo = sumAo / gpuAo.size();
  corner /= std::max(cornerCount, 1);
  open /= std::max(openCount, 1);
  bool aoOk =
      meanAo < 0.999 && outOfRange == 0 && cornerCount > 0 && openCount > 0 && corner < open - 0.05;
  std::printf(
      "embed_gdssao: estimator %s, mode %s; floor AO %.3f in the corner, %.3f in the open; "
      "%d pixels out of [0, 1]\n",
      ao::aoEstimatorName(settings.estimator), passes::aoModeName(ao->effectiveMode), corner, open,
      outOfRange);

#ifdef FOVEA_EXAMPLE_CPU_REFERENCE
  // 3. The hemisphere estimator against the CPU reference with the same
  // per-pixel counts, on the converted G-buffer the SSAO saw.
  if (settings.estimator == ao::AoEstimator::hemisphere && !onRateGrids) {
    const std::vector<float> encoded = graph.outputTexture(imported->normals).readFloats();
    std::vector<glm::vec3> normals;
    for (size_t i = 0; i < encoded.size(); i += 2)
      normals.push_back(reference::octahedralDecode({encoded[i], encoded[i + 1]}));
    const auto kernel = *ao::ssaoKernel(32);
    const passes::SsaoSettings s;
    auto cpu = reference::ssaoReference(
        {{W, H}, depth, normals}, imported->projection, kernel, ao::ssaoRotationNoise(),
        {settings.radiusM, s.biasM, s.biasDepthFactor, 32, glRowCounts});
    if (!cpu) return std::fprintf(stderr, "%s\n", cpu.error().message.c_str()), 1;
    double worstAo = 0.0;
    int over = 0;
    for (size_t i = 0; i < gpuAo.size(); ++i) {
      const double diff = std::abs(gpuAo[i] - (*cpu)[i]);
      worstAo = std::max(worstAo, diff);
      over += diff > 1.0 / 255.0;
    }
    aoOk = aoOk && over <= W * H / 1000;
    std::printf("embed_gdssao: GPU vs CPU reference: max |diff| %.5f, %d pixels over 1/255\n",
                worstAo, over);
  }
#endif
  std::printf(
      "embed_gdssao: %dx%d host G-buffer imported; depth conversion worst relative error "
      "%.2e; mean AO %.3f; mean %.1f samples per pixel\n",
      W, H, worstDepth, meanAo, sumSamples / gpuAo.size());
  glDeleteTextures(1, &hostDepth);
  glDeleteTextures(1, &hostNormals);
  std::printf("embed_gdssao: %s AO digest %016llx\n", onRateGrids ? "upsampled" : "raw",
              static_cast<unsigned long long>(digest(gpuAo)));
  const bool ok = worstDepth < 1e-4 && aoOk;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return gpu::exitStatusAfterGlErrors("embed_gdssao", ok ? 0 : 1);
}
