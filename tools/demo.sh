#!/usr/bin/env bash
# Installs what is missing, builds, and runs fovea's main job. Until the
# walkthrough game exists, that is rendering the demo frame headless (EGL,
# no display needed) through the render graph into out/.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
mkdir -p out
build/default/tools/fovea demo-frame --out out/demo.png --size 1280x720 --graph out/demo-graph.dot
echo "demo frame: $(pwd)/out/demo.png (render graph: out/demo-graph.dot)"
