#!/usr/bin/env bash
# install_and_embed.sh SOURCE_DIR BUILD_DIR IN_TREE_EXAMPLE CMAKE GENERATOR CXX LAUNCHER [CMAKE_ARG...]
# (LAUNCHER may be empty; the CMAKE_ARGs configure the consumer, e.g. its build type)
# The install test (ctest install_embed_gdssao):
#  1. cmake --install BUILD_DIR into a prefix outside the source tree;
#  2. copies examples/embed_gdssao.cpp and examples/consumer/ out of the tree,
#     builds them as an outside project (find_package(fovea CONFIG REQUIRED),
#     fovea::engine only) and installs the program into the same prefix;
#  3. no installed file, nor the consumer's build files, names the source tree;
#  4. the installed program, run for each estimator with the source tree
#     hidden (an empty tmpfs over it, in a private mount namespace), the
#     working directory outside it and FOVEA_SHADER_DIR unset, passes its own
#     checks and prints the raw-AO digest of the build tree's embed_gdssao
#     (whose hemisphere AO is checked against the CPU reference);
#  5. the program run from its build folder (not in the prefix) fails naming
#     where it looked for the shaders, and passes with
#     FOVEA_SHADER_DIR=fovea_SHADER_DIR from the package.
# The work folder is kept on failure and removed on success.
set -euo pipefail
src=$(realpath "$1") build=$2 intree=$3 cmake=$4 generator=$5 cxx=$6 launcher=$7
shift 7
consumer_args=("$@")

# One folder per build tree, so that ccache hits on a rerun.
work=${TMPDIR:-/tmp}/fovea-install-test-$(printf %s "$build" | md5sum | cut -c1-12)
work=$(realpath -m "$work")
case "$work/" in "$src"/*) echo "FAILED: work folder $work is inside the source tree"; exit 1 ;; esac
rm -rf "$work"
mkdir -p "$work/project/consumer" "$work/run"
prefix=$work/prefix
fail() { echo "FAILED: $*"; echo "(work folder kept: $work)"; exit 1; }
step() { echo "== $*"; }

step "1. cmake --install $build --prefix $prefix"
"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log" || fail "install (see $work/install.log)"
for f in lib/libfovea_engine.a lib/cmake/fovea/foveaConfig.cmake share/fovea/shaders/ssao.frag \
         include/fovea/engine/embed_gdssao.hpp; do
  [ -f "$prefix/$f" ] || fail "the install has no $f"
done
for f in include/fovea/engine/reference include/fovea/engine/image; do
  [ ! -e "$prefix/$f" ] || fail "the install has $f (the CPU references and images are not installed)"
done

step "2. the consumer project, built outside the tree"
cp "$src/examples/embed_gdssao.cpp" "$work/project/"
cp "$src/examples/consumer/CMakeLists.txt" "$work/project/consumer/"
"$cmake" -S "$work/project/consumer" -B "$work/build" -G "$generator" "${consumer_args[@]}" \
  -DCMAKE_CXX_COMPILER="$cxx" ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; fail "configuring the consumer"; }
grep -q "^fovea_DIR:PATH=$prefix/lib/cmake/fovea\$" "$work/build/CMakeCache.txt" ||
  fail "the consumer did not find fovea in $prefix: $(grep ^fovea_DIR "$work/build/CMakeCache.txt")"
shader_dir=$(sed -n 's/^-- fovea .*: shaders in //p' "$work/configure.log")
[ "$shader_dir" = "$prefix/share/fovea/shaders" ] || fail "fovea_SHADER_DIR is '$shader_dir'"
"$cmake" --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "building the consumer"; }
"$cmake" --install "$work/build" >>"$work/install.log" || fail "installing the consumer"
program=$prefix/bin/embed_gdssao
[ -x "$program" ] || fail "no $program"

step "3. nothing installed or built names $src"
if named=$(grep -rlF -- "$src" "$prefix" "$work/build"); then fail "these name the source tree: $named"; fi
echo "no file under $prefix or $work/build names it"

# Runs "$@" with the source tree hidden under an empty tmpfs, in $work/run,
# without FOVEA_SHADER_DIR unless given as the first argument (NAME=VALUE).
hidden() {
  local shader_env=()
  case "$1" in FOVEA_SHADER_DIR=*) shader_env=("$1"); shift ;; esac
  # Root (CI, a fresh machine's chroot) needs only a mount namespace; a chroot
  # may not create user namespaces, so --user is for everyone else.
  local isolate=(unshare --mount)
  [ "$(id -u)" -eq 0 ] || isolate=(unshare --user --map-root-user --mount)
  (cd "$work/run" && "${isolate[@]}" sh -c '
     mount -t tmpfs tmpfs "$0" || exit 97
     [ -z "$(ls -A "$0")" ] || exit 98
     exec "$@"' "$src" env -u FOVEA_SHADER_DIR "${shader_env[@]}" "$@")
}
if ! hidden true; then fail "cannot hide the source tree (unshare --mount as root, else --user --mount, and tmpfs needed)"; fi

step "4. the installed program, source tree hidden, against the build tree's"
for estimator in hemisphere gtao; do
  expected=$("$intree" --estimator "$estimator") || { echo "$expected"; fail "$intree --estimator $estimator"; }
  rc=0; got=$(hidden "$program" --estimator "$estimator" 2>&1) || rc=$?
  echo "$got"
  [ "$rc" -eq 0 ] || fail "$program --estimator $estimator exited $rc"
  want=$(grep "raw AO digest" <<<"$expected" || true)
  have=$(grep "raw AO digest" <<<"$got" || true)
  [ -n "$want" ] && [ "$want" = "$have" ] ||
    fail "$estimator: the installed program's '$have' differs from the build tree's '$want'"
  echo "$estimator: digest equals the build tree's"
done

step "5. run from its build folder: the shaders are not beside it"
rc=0; got=$(hidden "$work/build/embed_gdssao" 2>&1) || rc=$?
echo "$got"
[ "$rc" -ne 0 ] && [ "$rc" -lt 128 ] || fail "expected a clean failure without FOVEA_SHADER_DIR, got exit $rc"
grep -q "$work/share/fovea/shaders/.*file not found" <<<"$got" ||
  fail "the failure does not name $work/share/fovea/shaders"
got=$(hidden "FOVEA_SHADER_DIR=$shader_dir" "$work/build/embed_gdssao" 2>&1) ||
  { echo "$got"; fail "with FOVEA_SHADER_DIR=$shader_dir"; }
tail -n 1 <<<"$got"

rm -rf "$work"
echo "install test: ok"
