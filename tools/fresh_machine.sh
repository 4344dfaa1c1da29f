#!/usr/bin/env bash
# Measures a newcomer's path on a fresh Debian 12: debootstraps a minimal
# bookworm chroot under out/fresh-machine/, clones this repository at COMMIT
# into it (from outside: the chroot has no git yet), and inside runs, timing
# each phase:
#   setup  tools/setup.sh
#   build  cmake --preset default; cmake --build --preset default   (as tools/test.sh)
#   tests  tools/test.sh (its setup and build are no-ops by then; it runs ctest
#          and fails on a skipped test)
#   demo   FOVEA_DEMO_HEADLESS=1 tools/demo.sh
# then prints a table of the times, the load average and ctest's summary.
# A maintainer tool (root, debootstrap and a network; setup.sh does not install
# debootstrap). Each phase's output is in out/fresh-machine/<phase>.log.
#
#   tools/fresh_machine.sh [--keep] [COMMIT]   # COMMIT defaults to HEAD;
#                                              # --keep leaves the chroot in place
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$(pwd)"

keep=0
commit=HEAD
for arg in "$@"; do
  case "$arg" in
    --keep) keep=1 ;;
    -*) echo "fresh_machine.sh: unknown option $arg (expected --keep or a commit)" >&2; exit 2 ;;
    *) commit="$arg" ;;
  esac
done

fail() { echo "fresh_machine.sh: error: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root (debootstrap, chroot and mounts)"
command -v debootstrap >/dev/null 2>&1 || fail "debootstrap is not installed (apt-get install debootstrap)"
sha="$(git rev-parse --verify "$commit^{commit}" 2>/dev/null)" || fail "$commit is not a commit of $repo"

work="$repo/out/fresh-machine"
rootfs="$work/rootfs"
mounted=()  # mount points inside the chroot, in mount order

unmount_all() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount "${mounted[i]}" 2>/dev/null || umount --lazy "${mounted[i]}" || true
  done
  mounted=()
}
remove_rootfs() {
  # Never delete through a mount that is still there (it could be the host's /dev).
  if grep -q " $rootfs/" /proc/mounts; then
    fail "something is still mounted under $rootfs; unmount it first (grep $rootfs /proc/mounts)"
  fi
  rm -rf --one-file-system "$rootfs"
}
on_exit() {
  unmount_all
  if [ "$keep" -eq 0 ] && [ -d "$rootfs" ]; then remove_rootfs; fi
}
trap on_exit EXIT

[ -d "$rootfs" ] && remove_rootfs
mkdir -p "$work"
rm -f "$work"/*.log

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.0f", b - a }'; }
load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
started="$(now)"

echo "fresh_machine.sh: debootstrap --variant=minbase bookworm into $rootfs"
t0="$(now)"
debootstrap --variant=minbase bookworm "$rootfs" http://deb.debian.org/debian \
  >"$work/debootstrap.log" 2>&1 || { tail -20 "$work/debootstrap.log" >&2; fail "debootstrap failed (log: $work/debootstrap.log)"; }
bootstrap_s="$(elapsed "$t0" "$(now)")"
echo "fresh_machine.sh: debootstrap took $bootstrap_s s"

# The sources a Debian 12 installer writes: the release, its updates and security.
cat >"$rootfs/etc/apt/sources.list" <<'EOF'
deb http://deb.debian.org/debian bookworm main
deb http://deb.debian.org/debian bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
EOF
cp /etc/resolv.conf "$rootfs/etc/resolv.conf"
# Certificate authorities this machine trusts locally (a network whose proxy
# re-signs TLS needs them; usually there are none): copied where Debian keeps
# local CAs, so ca-certificates adds them when setup.sh installs it.
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  mkdir -p "$rootfs/usr/local/share/ca-certificates"
  cp /usr/local/share/ca-certificates/*.crt "$rootfs/usr/local/share/ca-certificates/"
  echo "fresh_machine.sh: copied this machine's local CA certificates: $(cd /usr/local/share/ca-certificates && echo *.crt)"
fi

mount_into() {  # mount_into TARGET MOUNT-ARGS...
  local target="$rootfs$1"
  shift
  mkdir -p "$target"
  mount "$@" "$target"
  mounted+=("$target")
}
# The chroot's root made a mount point of its own, as / is on a real machine:
# `unshare --mount` (the install test hides the source tree with it) makes /
# private first, which fails where / is only a directory ("cannot change root
# filesystem propagation").
mount_into / --bind "$rootfs"
mount_into /proc -t proc proc
mount_into /sys --bind /sys
mount_into /dev --bind /dev
mount_into /dev/pts --bind /dev/pts
mount_into /dev/shm -t tmpfs -o mode=1777 shm

echo "fresh_machine.sh: cloning $repo at $sha into the chroot's /root/fovea"
git clone --quiet "$repo" "$rootfs/root/fovea"
git -C "$rootfs/root/fovea" checkout --quiet --detach "$sha"

in_chroot() {  # in_chroot PHASE COMMAND: runs COMMAND in the clone, logs it, records its time
  local phase="$1" cmd="$2" t
  echo "fresh_machine.sh: $phase: $cmd"
  t="$(now)"
  if ! chroot "$rootfs" /usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8 \
       PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
       bash -c "cd /root/fovea && $cmd" >"$work/$phase.log" 2>&1; then
    tail -40 "$work/$phase.log" >&2
    fail "phase $phase failed after $(elapsed "$t" "$(now)") s (log: $work/$phase.log)"
  fi
  times+=("$phase $(elapsed "$t" "$(now)")")
  # Said as each phase ends, so a run cut short still tells what it measured.
  echo "fresh_machine.sh: $phase took ${times[-1]#* } s (load average $(cut -d' ' -f1-3 /proc/loadavg))"
}
times=()
in_chroot setup "tools/setup.sh"
in_chroot build 'cmake --preset default >/dev/null && cmake --build --preset default -j "$(nproc)"'
in_chroot tests "tools/test.sh"
in_chroot demo "FOVEA_DEMO_HEADLESS=1 tools/demo.sh"

total_s="$(elapsed "$started" "$(now)")"
load_after="$(cut -d' ' -f1-3 /proc/loadavg)"
fmt() { printf '%d:%02d' $(($1 / 60)) $(($1 % 60)); }
echo
echo "fresh Debian 12 (debootstrap minbase bookworm), commit $sha, $(nproc) cores"
echo "load average (1, 5, 15 min): before $load_before, after $load_after"
printf '%-10s %8s %8s\n' phase seconds "m:ss"
printf '%-10s %8s %8s\n' debootstrap "$bootstrap_s" "$(fmt "$bootstrap_s")"
for entry in "${times[@]}"; do
  printf '%-10s %8s %8s\n' "${entry% *}" "${entry#* }" "$(fmt "${entry#* }")"
done
printf '%-10s %8s %8s\n' total "$total_s" "$(fmt "$total_s")"
echo "ctest: $(grep -E 'tests passed|tests failed' "$work/tests.log" | tail -1)"
if grep -q 'The following tests did not run' "$work/tests.log"; then
  grep -A20 'The following tests did not run' "$work/tests.log"
else
  echo "ctest: no test skipped"
fi
tail -3 "$work/demo.log"
