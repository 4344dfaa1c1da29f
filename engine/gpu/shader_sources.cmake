# The GL-free shader source handling (preprocessor, log mapping); included by
# engine/gpu/CMakeLists.txt so that it can be listed apart from the GL wrappers.
target_sources(fovea_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/shader_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shader_log_mapping.cpp)
