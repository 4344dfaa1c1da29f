# All of these are Debian packages installed by tools/setup.sh.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenMesh REQUIRED)
# Debian's OpenImageIOConfig.cmake lists /usr/include/opencv4 (absent without
# libopencv-dev) as an include path, so OpenImageIO comes through pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(Threads REQUIRED)
if(FOVEA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
endif()
# Eye trackers (engine/gaze): Pupil Labs Core speaks ZeroMQ + msgpack.
find_package(cppzmq REQUIRED)
find_package(msgpack CONFIG REQUIRED)
# Asset pipeline (tools/assets): zlib inflates .ply.gz scans such as the Stanford dragon.
find_package(ZLIB REQUIRED)
# Ground-truth AO (engine/reference/ao_raytrace): Embree 3 from libembree-dev.
find_package(embree 3 REQUIRED)
# The game's HUD (game/hud.cpp): Dear ImGui from libimgui-dev, whose static
# library already holds the GLFW and OpenGL 3 backends (headers in backends/).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# Command lines of `fovea` and `fovea-walk`: CLI11 (header-only) from libcli11-dev.
find_package(CLI11 CONFIG REQUIRED)
