#!/usr/bin/env bash
# The main job: builds the release planner and runs the demo.
# Installs whatever Debian packages are missing first. Safe to run twice.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/bootstrap.sh
cmake --preset host-release >/dev/null
cmake --build --preset host-release -j 2 >&2
./build/host-release/sextant exact --pomdp examples/tiger.pomdp --depth 3 --planner adaptive
