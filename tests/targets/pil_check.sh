#!/usr/bin/env bash
# A processor-in-the-loop run: the host simulator drives the firmware image
# under emulation; passes when the mission reaches the goal.
#   pil_check.sh SEXTANT TARGET IMAGE [extra sextant pil flags]
set -euo pipefail
sextant=$1
target=$2
image=$3
shift 3
if [ ! -x "$sextant" ]; then
  echo "FAIL: host sextant not found at $sextant (build the host preset first; toolchain/test.sh does)" >&2
  exit 1
fi
out=$("$sextant" pil --target "$target" --firmware "$image" --json "$@")
echo "$out"
case "$out" in
  *'"reached_goal":true'*) echo "ok: $target reached the goal" ;;
  *) echo "FAIL: $target did not reach the goal" >&2; exit 1 ;;
esac
