// Line 1: the marker below sits on line 5 of this file.
#include "base.glsl"
float markerValue() {
  // line 4
  return ERROR_MARKER_IN_INCLUDE;
}
