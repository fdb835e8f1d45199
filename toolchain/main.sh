#!/usr/bin/env bash
# The main job: builds the release planner and flies the default beacon
# mission in the host simulator with the adaptive planner, writing the
# trajectory and plots to out/mission/. Then a short exact-planning demo on
# the bundled Tiger problem. Installs whatever Debian packages are missing
# first. Safe to run twice.
set -euo pipefail
cd "$(dirname "$0")/.."
bash toolchain/bootstrap.sh
cmake --preset host-release >/dev/null
cmake --build --preset host-release -j 2 --target sextant >&2
sextant=build/host-release/sextant

mkdir -p out/mission
echo "== the beacon mission (adaptive planner), plots in out/mission/ ==" >&2
"$sextant" run --planner adaptive --out out/mission

echo >&2
echo "== exact planning on examples/tiger.pomdp, depth 3 ==" >&2
"$sextant" exact --pomdp examples/tiger.pomdp --depth 3 --planner adaptive
