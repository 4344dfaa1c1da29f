include(${CMAKE_CURRENT_LIST_DIR}/shader_sources.cmake)
target_sources(fovea_engine PRIVATE
  buffer.cpp
  compute.cpp
  context.cpp
  debug.cpp
  format.cpp
  framebuffer.cpp
  headless_context.cpp
  keys.cpp
  live_objects.cpp
  program.cpp
  readback.cpp
  sampler.cpp
  texture.cpp
  timer.cpp
  vertex_array.cpp
  window.cpp)
# EGL only in headless_context.cpp, GLFW only in window.cpp (DESIGN.md).
target_link_libraries(fovea_engine PRIVATE PkgConfig::EGL glfw)
