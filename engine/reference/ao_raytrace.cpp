#include "engine/reference/ao_raytrace.hpp"

#include <embree3/rtcore.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <thread>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/ao/view_position.hpp"

namespace fovea::reference {

struct RayScene::State {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::size_t triangles = 0;
  ~State() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayScene::RayScene(std::unique_ptr<State> state) : state_(std::move(state)) {}
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;
RayScene::~RayScene() = default;

std::size_t RayScene::triangleCount() const { return state_->triangles; }

core::Result<RayScene> RayScene::build(std::span<const glm::vec3> positions,
                                       std::span<const std::uint32_t> indices) {
  if (positions.empty() || indices.empty() || indices.size() % 3 != 0)
    return core::fail("ray scene: ", positions.size(), " vertices and ", indices.size(),
                      " indices do not make a triangle list");
  for (std::uint32_t index : indices)
    if (index >= positions.size())
      return core::fail("ray scene: index ", index, " past the ", positions.size(), " vertices");
  auto state = std::make_unique<State>();
  state->device = rtcNewDevice(nullptr);
  if (!state->device)
    return core::fail("ray scene: Embree could not start (error ", rtcGetDeviceError(nullptr), ")");
  state->scene = rtcNewScene(state->device);
  rtcSetSceneBuildQuality(state->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(state->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree allocates (and pads) the buffers itself.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), positions.size()));
  auto* triangles = static_cast<std::uint32_t*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(std::uint32_t), indices.size() / 3));
  if (!vertices || !triangles) {
    rtcReleaseGeometry(geometry);
    return core::fail("ray scene: Embree could not allocate ", positions.size(), " vertices");
  }
  std::memcpy(vertices, positions.data(), positions.size_bytes());
  std::memcpy(triangles, indices.data(), indices.size_bytes());
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(state->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(state->scene);
  if (const RTCError error = rtcGetDeviceError(state->device); error != RTC_ERROR_NONE)
    return core::fail("ray scene: Embree failed to build the scene (error ", error, ")");
  state->triangles = indices.size() / 3;
  return RayScene(std::move(state));
}

bool RayScene::occluded(const glm::vec3& origin, const glm::vec3& direction,
                        float maxDistance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  ray.org_x = origin.x;
  ray.org_y = origin.y;
  ray.org_z = origin.z;
  ray.dir_x = direction.x;
  ray.dir_y = direction.y;
  ray.dir_z = direction.z;
  ray.tnear = 0.0f;
  ray.tfar = maxDistance;
  ray.mask = 0xFFFFFFFFu;
  rtcOccluded1(state_->scene, &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets -inf on a hit
}

namespace {

// SplitMix64: a full-avalanche hash, so neighbouring pixels get unrelated
// rotations.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double unitFromBits(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// Any orthonormal frame around unit n (Duff et al. 2017).
void tangentFrame(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

double aoAtPoint(const RayScene& scene, const glm::dvec3& p, const glm::dvec3& n, std::size_t index,
                 const AoRaytraceSettings& s) {
  if (glm::dot(n, n) < 0.5) return 1.0;
  const AoRayDirections directions(n, index, s);
  const glm::vec3 origin(aoRayOrigin(p, n, s));
  const auto radius = static_cast<float>(s.radiusM);
  int open = 0;
  for (int i = 0; i < directions.count(); ++i)
    if (!scene.occluded(origin, glm::vec3(directions(i)), radius)) ++open;
  return static_cast<double>(open) / directions.count();
}

}  // namespace

AoRayDirections::AoRayDirections(const glm::dvec3& normal, std::size_t index,
                                 const AoRaytraceSettings& s)
    : n_(normal), count_(s.raysPerPixel) {
  tangentFrame(n_, t_, b_);
  const std::uint64_t h = mix(s.seed ^ mix(index));
  shift1_ = unitFromBits(h);
  shift2_ = unitFromBits(mix(h));
}

glm::dvec3 AoRayDirections::operator()(int i) const {
  // Hammersley point, rotated; mapped to the disk and lifted to the
  // hemisphere (Malley): cosine-weighted directions.
  double u1 = (i + 0.5) / count_ + shift1_;
  double u2 = ao::radicalInverse(static_cast<unsigned>(i), 2) + shift2_;
  u1 -= std::floor(u1);
  u2 -= std::floor(u2);
  const double r = std::sqrt(u1), phi = 2.0 * std::numbers::pi * u2;
  const double x = r * std::cos(phi), y = r * std::sin(phi);
  const double z = std::sqrt(std::max(0.0, 1.0 - u1));
  return glm::normalize(x * t_ + y * b_ + z * n_);
}

glm::dvec3 aoRayOrigin(const glm::dvec3& p, const glm::dvec3& n, const AoRaytraceSettings& s) {
  return p + n * (s.relativeOffset * glm::length(p) + 1e-5);
}

core::Result<void> forEachAoPoint(std::size_t count, const AoRaytraceSettings& settings,
                                  const std::function<void(std::size_t)>& perPoint,
                                  const AoProgress& progress, const char* what) {
  // Work in chunks taken from a shared counter: threads stay busy however
  // uneven the cost, and the result does not depend on who ran what.
  constexpr std::size_t chunk = 256;
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  const unsigned threads = settings.threads > 0 ? static_cast<unsigned>(settings.threads)
                                                : std::max(1u, std::thread::hardware_concurrency());
  {
    std::vector<std::jthread> workers;
    for (unsigned w = 0; w < threads; ++w)
      workers.emplace_back([&] {
        while (!stop.load(std::memory_order_relaxed)) {
          const std::size_t begin = next.fetch_add(chunk);
          if (begin >= count) return;
          const std::size_t end = std::min(count, begin + chunk);
          for (std::size_t i = begin; i < end; ++i) perPoint(i);
          done.fetch_add(end - begin);
        }
      });
    // Poll often (small inputs end quickly), report about 5 times a second.
    for (int tick = 1; done.load() < count && !stop.load(); ++tick) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (progress && tick % 20 == 0 && !progress(done.load(), count)) stop = true;
    }
  }
  if (stop) return core::fail(what, ": stopped");
  if (progress) progress(count, count);
  return {};
}

core::Result<std::vector<double>> raytraceAoAtPoints(const RayScene& scene,
                                                     std::span<const glm::dvec3> points,
                                                     std::span<const glm::dvec3> normals,
                                                     const AoRaytraceSettings& settings,
                                                     const AoProgress& progress) {
  if (points.size() != normals.size())
    return core::fail("ray-traced AO: ", points.size(), " points but ", normals.size(), " normals");
  if (!(settings.radiusM > 0.0) || !std::isfinite(settings.radiusM))
    return core::fail("ray-traced AO: radius ", settings.radiusM, " m is not positive");
  if (settings.raysPerPixel < 1) return core::fail("ray-traced AO: need at least one ray");
  std::vector<double> ao(points.size(), 1.0);
  if (auto ok = forEachAoPoint(
          points.size(), settings,
          [&](std::size_t i) { ao[i] = aoAtPoint(scene, points[i], normals[i], i, settings); },
          progress, "ray-traced AO");
      !ok)
    return std::unexpected(ok.error());
  return ao;
}

core::Result<std::vector<double>> raytraceAo(const RayScene& scene, const GBufferView& gbuffer,
                                             const glm::mat4& projection,
                                             const AoRaytraceSettings& settings,
                                             const AoProgress& progress) {
  if (auto ok = checkGBufferView(gbuffer); !ok) return std::unexpected(ok.error());
  auto p = ao::reversedZProjection(projection);
  if (!p) return std::unexpected(p.error());
  const std::size_t n = gbuffer.depth.size();
  std::vector<glm::dvec3> points(n), normals(n, glm::dvec3(0.0));
  for (int y = 0; y < gbuffer.size.y; ++y)
    for (int x = 0; x < gbuffer.size.x; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * gbuffer.size.x + x;
      if (ao::isSkyDepth(gbuffer.depth[i])) continue;  // zero normal: AO 1
      points[i] = ao::viewPositionFromDepth({x, y}, gbuffer.size, gbuffer.depth[i], *p);
      normals[i] = glm::normalize(glm::dvec3(gbuffer.normals[i]));
    }
  return raytraceAoAtPoints(scene, points, normals, settings, progress);
}

}  // namespace fovea::reference
