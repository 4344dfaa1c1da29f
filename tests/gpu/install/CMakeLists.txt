# install_embed_gdssao: cmake --install of this build into a prefix outside
# the source tree, examples/embed_gdssao.cpp built against it as an outside
# project (examples/consumer: find_package(fovea CONFIG REQUIRED),
# fovea::engine) and run with the source tree hidden; its AO must equal the
# build tree's bit for bit (install_and_embed.sh says each step).
# The consumer is built like this build (its type; the sanitizers of the
# asan preset, which the installed archive was compiled with), so that its AO
# can be held to the build tree's bit for bit.
set(consumer_args -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE})
if(FOVEA_SANITIZE)
  list(APPEND consumer_args "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -fno-omit-frame-pointer"
                            -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
add_test(NAME install_embed_gdssao
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_and_embed.sh
          ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} $<TARGET_FILE:embed_gdssao>
          ${CMAKE_COMMAND} ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}"
          ${consumer_args})
set_tests_properties(install_embed_gdssao PROPERTIES LABELS "gpu;install" TIMEOUT 600)
