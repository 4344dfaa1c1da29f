#include "engine/gpu/live_objects.hpp"

#include <array>
#include <atomic>

#include "engine/core/result.hpp"

namespace fovea::gpu {
namespace {

constexpr std::size_t kKinds = static_cast<std::size_t>(GlObjectKind::vertexArray) + 1;
std::array<std::atomic<std::int64_t>, kKinds> live{};

std::int64_t count(GlObjectKind kind) {
  return live[static_cast<std::size_t>(kind)].load(std::memory_order_relaxed);
}

}  // namespace

namespace detail {
void countGlObject(GlObjectKind kind, int delta) {
  live[static_cast<std::size_t>(kind)].fetch_add(delta, std::memory_order_relaxed);
}
}  // namespace detail

LiveGlObjects liveGlObjects() {
  return {.textures = count(GlObjectKind::texture),
          .buffers = count(GlObjectKind::buffer),
          .framebuffers = count(GlObjectKind::framebuffer),
          .programs = count(GlObjectKind::program),
          .samplers = count(GlObjectKind::sampler),
          .vertexArrays = count(GlObjectKind::vertexArray)};
}

std::string describe(const LiveGlObjects& l) {
  return core::concat("textures ", l.textures, ", buffers ", l.buffers, ", framebuffers ",
                      l.framebuffers, ", programs ", l.programs, ", samplers ", l.samplers,
                      ", vertex arrays ", l.vertexArrays);
}

}  // namespace fovea::gpu
