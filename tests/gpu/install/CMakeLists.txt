# install_embed_gdssao: cmake --install of this build into a prefix outside
# the source tree, examples/embed_gdssao.cpp built against it as an outside
# project (examples/consumer: find_package(fovea CONFIG REQUIRED),
# fovea::engine) and run with the source tree hidden; its AO must equal the
# build tree's bit for bit (install_and_embed.sh says each step).
add_test(NAME install_embed_gdssao
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_and_embed.sh
          ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} $<TARGET_FILE:embed_gdssao>
          ${CMAKE_COMMAND} ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(install_embed_gdssao PROPERTIES LABELS "gpu;install" TIMEOUT 600)
