#pragma once
// The physical display the viewer looks at, and the angles it subtends.
//
// Model (paper Sect. 3, DESIGN.md "The model"): the eye sits on the axis
// through the screen centre, `viewingDistanceCm` in front of it. Eye space is
// right-handed with -Z forward, +Y up, in centimetres; the screen is the plane
// z = -viewingDistanceCm. Pixel positions are continuous render-pixel
// coordinates, origin at the top-left corner of the picture, +y down, so the
// centre of pixel (i, j) is (i + 0.5, j + 0.5).
#include <string>
#include <string_view>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/core/result.hpp"

namespace fovea::foveation {

// Which pixel grid a per-pixel angle refers to: the picture is rendered at
// `renderPx` and scaled to the panel's `nativePx`.
enum class PixelGrid { render, native };

struct DisplayGeometry {
  double widthCm = 51.0;
  double heightCm = 28.5;
  double viewingDistanceCm = 65.0;
  glm::ivec2 nativePx{1920, 1080};
  glm::ivec2 renderPx{1280, 720};

  // The paper's apparatus (Sect. 4.4): 22" LCD, 51 x 28.5 cm, 1920 x 1080
  // native, rendered at 1280 x 720, chin rest at 65 cm.
  static DisplayGeometry paper();

  // Checks every field (finite, positive); `source` names where the values
  // came from in the error message.
  core::Result<void> check(std::string_view source = "display geometry") const;
  // A checked DisplayGeometry (check() on the given values).
  static core::Result<DisplayGeometry> make(double widthCm, double heightCm,
                                            double viewingDistanceCm, glm::ivec2 nativePx,
                                            glm::ivec2 renderPx,
                                            std::string_view source = "display geometry");

  // Parses "paper" or "W_CM,H_CM,D_CM" (the native resolution is then taken
  // to equal the render resolution).
  static core::Result<DisplayGeometry> parse(std::string_view text, glm::ivec2 renderPx,
                                             std::string_view source = "--display");

  // The same physical display rendered at another resolution.
  DisplayGeometry withRenderSize(glm::ivec2 size) const;

  // Where a render-pixel position lies on the screen, in eye space (cm).
  glm::dvec3 eyeSpacePointCm(glm::dvec2 pixelPx) const;

  // Angle in degrees between the eye->a and eye->b rays, computed as
  // atan2(|a x b|, a . b), which stays exact near 0 deg where acos does not.
  double eccentricityDeg(glm::dvec2 pixelPx, glm::dvec2 gazePx) const;

  // The visual angle one pixel of `grid` spans at a render-pixel position:
  // the angle between its left and right edges (horizontal), or top and
  // bottom edges (vertical). Pixels shrink in angle away from the centre.
  double degreesPerPixelX(glm::dvec2 atPx, PixelGrid grid = PixelGrid::render) const;
  double degreesPerPixelY(glm::dvec2 atPx, PixelGrid grid = PixelGrid::render) const;
  // Mean of the horizontal and vertical spans, inverted.
  double pixelsPerDegree(glm::dvec2 atPx, PixelGrid grid = PixelGrid::render) const;

  glm::dvec2 centrePx() const { return glm::dvec2(renderPx) * 0.5; }
  bool operator==(const DisplayGeometry&) const = default;
};

// "51x28.5cm@65cm native=1920x1080 render=1280x720": for logs and headers.
std::string describe(const DisplayGeometry& display);

}  // namespace fovea::foveation
