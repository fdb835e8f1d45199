#!/usr/bin/env bash
# Builds and runs every test: the host suites (debug build), the same suites
# under AddressSanitizer + UBSan, and (once the cross targets exist) the
# suites cross-compiled for aarch64 and the Cortex-M7 under qemu.
# Installs whatever Debian packages are missing first. Safe to run twice.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/bootstrap.sh --cross --fuzz --test

jobs=2
run_preset() {
  echo "== $1 ==" >&2
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$jobs"
  ctest --preset "$1" -j "$jobs"
  echo "== $1: done at ${SECONDS} s since the start ==" >&2
}

run_preset host-debug
# The lint checks (.clang-format everywhere; .clang-tidy on core/, firmware/
# and apps/ through host-debug's compile commands): any finding fails.
echo "== lint ==" >&2
bash toolchain/lint.sh --scope embedded
echo "== lint: done at ${SECONDS} s since the start ==" >&2
run_preset host-asan
# The cross targets: the same suites built for aarch64 Linux and the
# Cortex-M7, run under qemu-aarch64 and qemu-system-arm -M mps2-an500.
run_preset aarch64
run_preset cortex-m7

# Sextant as another project uses it: examples/consumer against the installed
# host-debug and cortex-m7 builds, and with add_subdirectory
# (docs/packaging.md). 77 means skipped (it says why).
echo "== consumer ==" >&2
rc=0
bash toolchain/consumer-check.sh || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then exit "$rc"; fi
echo "== consumer: done at ${SECONDS} s since the start ==" >&2
