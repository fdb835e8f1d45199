#!/usr/bin/env bash
# A processor-in-the-loop run: the host simulator drives the firmware image
# under emulation; passes when the mission reaches the goal. Exits 77
# (ctest: skipped) when the host's sextant is not built: a cross preset's
# ctest finds it in another preset's build tree.
#   pil_check.sh SEXTANT TARGET IMAGE [extra sextant pil flags]
sextant=$1
target=$2
image=$3
shift 3
source "$(dirname "$0")/lib.sh"
skip_unless_built "$sextant" "host sextant" host-debug
out=$("$sextant" pil --target "$target" --firmware "$image" --json "$@")
echo "$out"
case "$out" in
  *'"reached_goal":true'*) echo "ok: $target reached the goal" ;;
  *) echo "FAIL: $target did not reach the goal" >&2; exit 1 ;;
esac
