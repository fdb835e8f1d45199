#!/usr/bin/env bash
# Sextant as another project uses it (docs/packaging.md): examples/consumer,
# a project of its own with a model of its own, built and run against
#   1. the host build installed to a scratch prefix (find_package);
#   2. the same source tree added with add_subdirectory (host);
#   3. the cortex-m7 build installed to a second prefix: the example
#      cross-built with the package's toolchain file into a bare-metal image,
#      checked for heap and exception symbols, and run under qemu.
# Each run must pass the conformance kit, plan, close the loop and exit 0,
# and the Cortex-M7 image must print exactly what the host build printed
# (the same seeds give the same numbers on every target).
#
#   toolchain/consumer-check.sh [HOST_BUILD [M7_BUILD]]
#
# Defaults: build/host-debug and build/cortex-m7, configured by their
# presets (toolchain/test.sh runs this after them). Only the installed
# libraries are built here (target sextant_package), not the tests.
# Exit 0: passed; 1: failed; 77: skipped (a build or the cross toolchain is
# missing; the message says what to do). SEXTANT_CONSUMER_JOBS: build jobs
# (default 1).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
host_build=${1:-$root/build/host-debug}
m7_build=${2:-$root/build/cortex-m7}
jobs=${SEXTANT_CONSUMER_JOBS:-1}
example=$root/examples/consumer
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

say() { echo "consumer-check: $*" >&2; }
fail() { say "FAIL: $*"; exit 1; }
skip() { say "SKIP: $*"; exit 77; }
stage_start=$SECONDS
done_stage() { say "$1 passed ($((SECONDS - stage_start)) s)"; stage_start=$SECONDS; }

# The lines every run prints when it works (examples/consumer/src/main.cpp).
check_output() {
  local what=$1 out=$2
  for line in '^conformance: ok ' '^adaptive: action ' '^full: action ' '^planners agree: ' \
              '^step 11: ' '^total reward: .* over 12 steps$'; do
    grep -qE "$line" "$out" || { cat "$out" >&2; fail "$what: no line matching '$line'"; }
  done
}

configure_quiet() {
  local log=$1
  shift
  cmake "$@" >"$log" 2>&1 || { cat "$log" >&2; fail "configure failed: cmake $*"; }
}
build_quiet() {
  local log=$1
  shift
  cmake --build "$@" -j "$jobs" >"$log" 2>&1 || { tail -40 "$log" >&2; fail "build failed: cmake --build $*"; }
}

[ -f "$host_build/CMakeCache.txt" ] || skip "no host build at $host_build (cmake --preset host-debug)"

# 1. The host package.
build_quiet "$work/host-lib.log" "$host_build" --target sextant_package
cmake --install "$host_build" --prefix "$work/host" >"$work/host-install.log" 2>&1 ||
  { cat "$work/host-install.log" >&2; fail "cmake --install $host_build"; }
configure_quiet "$work/host-cfg.log" -S "$example" -B "$work/consumer-host" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/host"
build_quiet "$work/host-build.log" "$work/consumer-host"
"$work/consumer-host/corridor_door" >"$work/host.txt" ||
  { rc=$?; cat "$work/host.txt" >&2; fail "host run exited $rc"; }
check_output host "$work/host.txt"
cat "$work/host.txt" >&2
done_stage "host, installed package:"

# 2. The same project with Sextant's source tree added by add_subdirectory.
configure_quiet "$work/sub-cfg.log" -S "$example" -B "$work/consumer-sub" -DCMAKE_BUILD_TYPE=Release \
  -DCONSUMER_SEXTANT_SOURCE_DIR="$root"
build_quiet "$work/sub-build.log" "$work/consumer-sub" --target corridor_door
"$work/consumer-sub/corridor_door" >"$work/sub.txt" || fail "add_subdirectory run exited $?"
diff "$work/host.txt" "$work/sub.txt" >&2 ||
  fail "the add_subdirectory build printed something else than the package build"
done_stage "host, add_subdirectory:"

# 3. The Cortex-M7 package.
for tool in arm-none-eabi-g++ arm-none-eabi-nm qemu-system-arm; do
  command -v "$tool" >/dev/null || skip "$tool not found (toolchain/bootstrap.sh --cross installs it)"
done
[ -f "$m7_build/CMakeCache.txt" ] || skip "no cortex-m7 build at $m7_build (cmake --preset cortex-m7)"
build_quiet "$work/m7-lib.log" "$m7_build" --target sextant_package
cmake --install "$m7_build" --prefix "$work/m7" >"$work/m7-install.log" 2>&1 ||
  { cat "$work/m7-install.log" >&2; fail "cmake --install $m7_build"; }
toolchain_dir=$work/m7/share/sextant/toolchain
configure_quiet "$work/m7-cfg.log" -S "$example" -B "$work/consumer-m7" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$toolchain_dir/cortex-m7.cmake" -DSextant_DIR="$work/m7/lib/cmake/Sextant"
build_quiet "$work/m7-build.log" "$work/consumer-m7"
image=$work/consumer-m7/corridor_door.elf
[ -f "$image" ] || fail "no image $image"
bash "$root/tests/targets/check_no_heap.sh" arm-none-eabi-nm "$image" >&2
arm-none-eabi-size "$image" >&2
# The semihosting console is qemu's standard error.
SEXTANT_QEMU_TIMEOUT=${SEXTANT_QEMU_TIMEOUT:-300} "$toolchain_dir/qemu-mps2-an500.sh" "$image" \
  >"$work/m7-stdout.txt" 2>"$work/m7.txt" || { rc=$?; cat "$work/m7.txt" >&2; fail "the image exited $rc under qemu"; }
check_output cortex-m7 "$work/m7.txt"
grep '^mps2-an500: stack used' "$work/m7.txt" >&2 || true
grep -v '^mps2-an500: stack used' "$work/m7.txt" | diff "$work/host.txt" - >&2 ||
  fail "the Cortex-M7 image printed something else than the host build (above: host <, M7 >)"
done_stage "cortex-m7, installed package, under qemu (same output as the host):"
