#pragma once
// Draws shaders/fullscreen.vert's one covering triangle. Core profile needs a
// vertex array bound even when no attribute is read; this owns an empty one.
#include "engine/gpu/vertex_array.hpp"

namespace fovea::gpu {

class FullscreenTriangle {
 public:
  FullscreenTriangle() : vao_("fullscreen triangle") {}
  void draw() const {
    vao_.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }

 private:
  VertexArray vao_;
};

}  // namespace fovea::gpu
