#!/usr/bin/env bash
# usage: validate_shaders.sh FOVEA GLSLANG_VALIDATOR
# Emits every shader variant the passes declare (`fovea shaders --emit`) and
# compiles each file with glslangValidator in its plain GLSL mode (no -V/-G:
# the file's own `#version 450` selects desktop GLSL, and `#line L N` with a
# source-string number is standard GLSL). Fails when any file fails, printing
# glslang's log mapped back to the original files, and when nothing was
# emitted, so that an empty catalogue cannot pass.
set -euo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: $0 FOVEA GLSLANG_VALIDATOR" >&2
  exit 2
fi
fovea=$1
glslang=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/fovea-shaders.XXXXXX")
trap 'rm -rf "$out"' EXIT

"$fovea" shaders --emit "$out/emitted"

shopt -s nullglob
files=("$out"/emitted/*.vert "$out"/emitted/*.frag "$out"/emitted/*.comp)
if [[ ${#files[@]} -eq 0 ]]; then
  echo "FAIL: fovea shaders --emit wrote no shader files;" \
    "expected passes::declaredShaderPrograms() to declare at least one program" >&2
  exit 1
fi

failed=0
for file in "${files[@]}"; do
  if "$glslang" "$file" >"$out/log.txt" 2>&1; then
    echo "ok    $(basename "$file")"
  else
    echo "FAIL  $(basename "$file")"
    "$fovea" shaders --map-log "$out/log.txt" --sources "$file.sources" | sed 's/^/      /'
    failed=$((failed + 1))
  fi
done
echo "$((${#files[@]} - failed)) of ${#files[@]} shader files valid"
[[ $failed -eq 0 ]]
