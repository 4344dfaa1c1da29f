#pragma once
// The one way engine code reaches OpenGL: libepoxy resolves the 4.5 core entry
// points for whichever context (EGL or GLFW) is current.
#include <epoxy/gl.h>
