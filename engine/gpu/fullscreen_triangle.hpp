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
  // `instances` × `vertices` vertices from the same attribute-less vertex
  // array: for vertex shaders that place their triangles from gl_VertexID
  // and gl_InstanceID (multi-rate AO's tile quads).
  void drawInstances(int vertices, int instances) const {
    vao_.bind();
    glDrawArraysInstanced(GL_TRIANGLES, 0, vertices, instances);
  }

 private:
  VertexArray vao_;
};

}  // namespace fovea::gpu
