#!/usr/bin/env bash
# tools/gpu_bundle.sh [BUNDLE_DIR]: makes a folder that runs tools/gpu_check.sh
# on a GPU machine with no network and none of our packages, only the NVIDIA
# driver with its EGL/GL libraries and glvnd (docs/bench.md, "Timing on a GPU").
#
#   BUNDLE_DIR/gpu_check.sh       the check (copied from tools/)
#   BUNDLE_DIR/bin/fovea          from a Release build
#   BUNDLE_DIR/shaders/           the GLSL (FOVEA_SHADER_DIR)
#   BUNDLE_DIR/assets/scenes/     cathedral.json, dragon_box.json
#   BUNDLE_DIR/build/assets/      cathedral.glb, box.glb, dragon.glb from the build tree
#   BUNDLE_DIR/lib/               every shared library `ldd bin/fovea` names, except
#                                 the driver's and glibc's (below)
#   BUNDLE_DIR/MANIFEST.txt       commit, build, libraries, the glibc it needs
#
# Libraries left out, because the GPU machine has them and ours must not
# shadow them: the GL/EGL dispatch (libEGL, libGL, libGLX, libGLdispatch,
# libOpenGL, libGLES*: glvnd, which loads the NVIDIA driver) and glibc
# (libc, libm, libdl, libpthread, librt, libresolv, ld-linux), which must
# match the machine's dynamic loader. libstdc++ and libgcc_s ARE shipped:
# bookworm's (GCC 12, GLIBCXX_3.4.30) is newer than many targets' and is
# backwards compatible, so the bundle's serves older programs too. What the
# bundle cannot carry is a newer glibc: MANIFEST.txt and glibc_required name
# the newest GLIBC_ symbol version the binaries need, and gpu_check.sh
# compares it with the machine's.
#
# FOVEA_BUILD_DIR picks the build tree (default build/default, the Release
# preset); if it has no CMakeCache.txt it is configured as Release without
# tests. The dragon must have been baked (tools/setup.sh fetches it, the
# build bakes it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FOVEA_BUILD_DIR:-$root/build/default}"
bundle="${1:-$root/build/gpu-bundle}"
die() { echo "gpu_bundle.sh: $*" >&2; exit 1; }

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFOVEA_BUILD_TESTS=OFF
fi
type="$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
[ "$type" = Release ] || die "$build is a '$type' build; the bundle times a Release build"
cmake --build "$build" --target fovea fovea_assets_generated
fovea="$build/tools/fovea"
[ -x "$fovea" ] || die "no fovea binary at $fovea"
for glb in cathedral box dragon; do
  [ -s "$build/assets/$glb.glb" ] ||
    die "$build/assets/$glb.glb is missing (the dragon: run tools/setup.sh, then build again)"
done

rm -rf "$bundle"
mkdir -p "$bundle/bin" "$bundle/lib" "$bundle/assets/scenes" "$bundle/build/assets"
cp "$fovea" "$bundle/bin/fovea"
cp -r "$root/shaders" "$bundle/shaders"
cp "$root/assets/scenes/cathedral.json" "$root/assets/scenes/dragon_box.json" "$bundle/assets/scenes/"
cp "$build/assets/cathedral.glb" "$build/assets/box.glb" "$build/assets/dragon.glb" "$bundle/build/assets/"
cp "$root/tools/gpu_check.sh" "$bundle/gpu_check.sh"

# ldd's "soname => path" lines: copy each library (symlinks resolved) under
# its soname, which is what the loader looks for.
left_out='^(linux-vdso|ld-linux|libc\.so|libm\.so|libdl\.so|libpthread\.so|librt\.so|libresolv\.so|libutil\.so|libEGL|libGL\.so|libGLX|libGLdispatch|libOpenGL|libGLES|libnvidia|libcuda)'
shipped=() skipped=()
while read -r name arrow path _; do
  [ "$arrow" = "=>" ] && [ -f "$path" ] || continue
  if [[ "$name" =~ $left_out ]]; then skipped+=("$name"); continue; fi
  cp -L "$path" "$bundle/lib/$name"
  shipped+=("$name")
done < <(ldd "$fovea")
# libepoxy opens libEGL/libGL with dlopen (not in ldd): glvnd's, on the machine.

glibc="$(objdump -T "$bundle/bin/fovea" "$bundle"/lib/*.so* 2>/dev/null |
         grep -o 'GLIBC_[0-9][0-9.]*' | sed 's/GLIBC_//' | sort -uV | tail -1)"
echo "$glibc" > "$bundle/glibc_required"
{
  echo "fovea GPU bundle, made $(date -u +%Y-%m-%dT%H:%M:%SZ) by tools/gpu_bundle.sh"
  echo "commit: $(git -C "$root" rev-parse HEAD 2>/dev/null || echo unknown)$(git -C "$root" diff --quiet 2>/dev/null || echo ' (with uncommitted changes)')"
  echo "build: $build ($type), $("$bundle/bin/fovea" version 2>/dev/null | head -1 || true)"
  echo "needs glibc >= $glibc (not shipped: it must match the machine's loader)"
  echo "shipped in lib/ (${#shipped[@]}): ${shipped[*]}"
  echo "left to the machine: ${skipped[*]} and libEGL/libGL through glvnd (dlopened by libepoxy)"
} > "$bundle/MANIFEST.txt"
echo "gpu_bundle.sh: $bundle: ${#shipped[@]} libraries, needs glibc >= $glibc; $(du -sh "$bundle" | cut -f1) in all"
echo "  copy the folder to the GPU machine and run ./gpu_check.sh in it"
