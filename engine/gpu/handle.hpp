#pragma once
// A move-only owner of one GL object name. Each wrapper supplies its kind of
// object (for the live counts, live_objects.hpp) and how it is deleted; a
// moved-from handle owns nothing.
#include <utility>

#include "engine/gpu/gl.hpp"
#include "engine/gpu/live_objects.hpp"

namespace fovea::gpu {

template <GlObjectKind Kind, void (*Delete)(GLuint)>
class GlHandle {
 public:
  GlHandle() = default;
  // Takes ownership of `name` (0: none, not counted).
  explicit GlHandle(GLuint name) : name_(name) {
    if (name_ != 0) detail::countGlObject(Kind, +1);
  }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;
  // Moves hand the name (and so the count) over; only reset() gives it up.
  GlHandle(GlHandle&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlHandle& operator=(GlHandle&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  ~GlHandle() { reset(); }

  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_ == 0) return;
    Delete(std::exchange(name_, 0));
    detail::countGlObject(Kind, -1);
  }

 private:
  GLuint name_ = 0;
};

}  // namespace fovea::gpu
