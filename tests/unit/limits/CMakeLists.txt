# Sizes checked before allocation: each parser (glTF with its images, the
# mesh reader of `fovea bake`, the gaze trace, Pupil and Open Gaze input)
# given an input that declares gigabytes, run in a child process whose
# address space is limited to a few hundred MB above its use
# (bounded_memory.hpp). Sanitizer builds skip them, saying why.
fovea_add_gtest(limits_tests LABEL unit
  SOURCES gltf_limits_test.cpp mesh_limits_test.cpp gaze_limits_test.cpp
  LIBS fovea_assets ZLIB::ZLIB TinyGLTF::TinyGLTF cppzmq msgpackc-cxx)
