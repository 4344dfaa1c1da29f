# embed_gdssao as someone else's project: it knows fovea only through an
# installed package (README, "Embedding GD-SSAO in your project"):
#   cmake --install build/default --prefix /opt/fovea
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=/opt/fovea \
#         -DCMAKE_INSTALL_PREFIX=/opt/fovea
#   cmake --build /tmp/consumer && cmake --install /tmp/consumer
#   /opt/fovea/bin/embed_gdssao
# Installed into fovea's prefix, the program finds the shaders by itself;
# run elsewhere it needs FOVEA_SHADER_DIR=${fovea_SHADER_DIR}.
cmake_minimum_required(VERSION 3.25)
project(embed_gdssao_consumer LANGUAGES CXX)

find_package(fovea 0.1 CONFIG REQUIRED)
message(STATUS "fovea ${fovea_VERSION}: shaders in ${fovea_SHADER_DIR}")

add_executable(embed_gdssao ../embed_gdssao.cpp)
target_link_libraries(embed_gdssao PRIVATE fovea::engine)
install(TARGETS embed_gdssao)
