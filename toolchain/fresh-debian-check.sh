#!/usr/bin/env bash
# Runs the README's test command the way a new user's machine runs it: in a
# brand-new minimal Debian 12 (bookworm) root made by debootstrap, holding
# only git and a clone of this repository (no compiler, no CMake, no Python).
# Whatever the tests need must then come from the project's own scripts.
#
#   toolchain/fresh-debian-check.sh [--keep] [ROOT]
#
# ROOT defaults to build/fresh-debian (made anew each run unless --keep
# reuses a root made before). The clone is of this repository's HEAD, so
# commit first. Needs root (debootstrap, chroot, mounts) and the network
# that apt uses here: the mirror is read from this machine's apt sources.
# Exit code: the test command's.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD

keep=0
root=""
for arg in "$@"; do
  case "$arg" in
    --keep) keep=1 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "fresh-debian-check.sh: unknown option '$arg' (accepted: --keep, --help)" >&2; exit 2 ;;
    *) root=$arg ;;
  esac
done
root=$(realpath -m "${root:-build/fresh-debian}")

if [ "$(id -u)" -ne 0 ]; then
  echo "fresh-debian-check.sh: needs root (debootstrap and chroot)" >&2
  exit 2
fi

# The Debian archive this machine's apt already uses (deb822 or one-line format).
mirror=$(sed -n 's/^URIs:[[:space:]]*\([^[:space:]]*\/debian\)[[:space:]]*$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -n1)
if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
  mirror=$(awk '$1 == "deb" && $2 ~ /\/debian\/?$/ { print $2; exit }' /etc/apt/sources.list)
fi
if [ -z "$mirror" ]; then
  echo "fresh-debian-check.sh: found no Debian archive in /etc/apt/sources.list*" >&2
  exit 1
fi

if ! command -v debootstrap >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap >&2
fi

mounted=()
cleanup() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[$i]}" 2>/dev/null || true; done
}
trap cleanup EXIT
bind() {
  mkdir -p "$root$1"
  mount --bind "$1" "$root$1"
  mounted+=("$root$1")
}

if [ $keep -eq 0 ] || [ ! -x "$root/usr/bin/apt-get" ]; then
  rm -rf "$root"
  echo "== debootstrap --variant=minbase bookworm $root ==" >&2
  debootstrap --variant=minbase bookworm "$root" "$mirror" >&2
fi

# The same apt setup as this machine (mirror, its options), and name resolution.
cp -a /etc/apt/sources.list.d/. "$root/etc/apt/sources.list.d/" 2>/dev/null || true
[ -f /etc/apt/sources.list ] && cp /etc/apt/sources.list "$root/etc/apt/sources.list"
find "$root/etc/apt/sources.list.d" -name '*.disabled*' -delete
cp /etc/apt/apt.conf.d/99* "$root/etc/apt/apt.conf.d/" 2>/dev/null || true
cp -L /etc/resolv.conf "$root/etc/resolv.conf"

mount -t proc proc "$root/proc" && mounted+=("$root/proc")
bind /dev
bind /dev/pts
bind /sys

echo "== git and the clone ==" >&2
chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin DEBIAN_FRONTEND=noninteractive \
  sh -c 'apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates >/dev/null'
rm -rf "$root/root/sextant"
git clone -q --no-hardlinks "$repo" "$root/root/sextant"
echo "== the README's test command in the fresh root (clone of $(git -C "$repo" rev-parse --short HEAD)) ==" >&2
for tool in cc c++ g++ cmake python3; do
  if chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin sh -c "command -v $tool" >/dev/null; then
    echo "fresh-debian-check.sh: the root already has $tool before the test command runs" >&2
    exit 1
  fi
done
start=$SECONDS
status=0
chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 CI=true \
  bash -c 'cd /root/sextant && bash toolchain/test.sh' || status=$?
echo "== fresh-debian-check: test command exited $status after $((SECONDS - start)) s ==" >&2
exit $status
