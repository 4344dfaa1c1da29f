#pragma once
// How many GL objects of each kind the RAII wrappers own right now. Counted
// where ownership lives, in GlHandle (handle.hpp): +1 when a handle takes a
// name, −1 when it deletes one. A move hands the name over and changes no
// count, and a moved-from handle deletes nothing, so the counts follow
// ownership under any sequence of moves. Names a wrapper does not own
// (Texture2D::borrow, the default framebuffer) are never counted. The soak
// run (game/soak_run.hpp) compares them between two frames; a leak of one
// texture a frame shows as a difference, however long the run.
#include <cstdint>
#include <string>

namespace fovea::gpu {

enum class GlObjectKind { texture, buffer, framebuffer, program, sampler, vertexArray };

struct LiveGlObjects {
  std::int64_t textures = 0;  // Texture2D and BufferTexture
  std::int64_t buffers = 0;
  std::int64_t framebuffers = 0;
  std::int64_t programs = 0;
  std::int64_t samplers = 0;
  std::int64_t vertexArrays = 0;
  bool operator==(const LiveGlObjects&) const = default;
};

LiveGlObjects liveGlObjects();
// "textures 41, buffers 12, framebuffers 9, programs 30, samplers 2, vertex arrays 3"
std::string describe(const LiveGlObjects& live);

namespace detail {
// Only GlHandle calls these. Atomic, so a wrapper made or dropped on another
// thread (none is today) cannot lose a count.
void countGlObject(GlObjectKind kind, int delta);
}  // namespace detail

}  // namespace fovea::gpu
