#!/usr/bin/env bash
# Paired seeds of the default beacon mission, flown without a deadline and
# with one the planner never reaches (--deadline-ms 100000, a clock that runs
# in real time): the actions must be the same, and no cycle may hold.
#
#   toolchain/compare-deadline.sh [SEXTANT] [SEEDS]
#
# SEXTANT defaults to build/host-release/sextant (toolchain/main.sh builds it),
# SEEDS to 30. Prints one line per seed and a summary; exits 1 if any seed's
# actions differ or any cycle held still.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/host-release/sextant}
seeds=${2:-30}
[[ -x "$bin" ]] || { echo "compare-deadline.sh: $bin not found (run toolchain/main.sh first)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for s in $(seq 1 "$seeds"); do
  "$bin" run --seed "$s" --json 2>/dev/null >"$out/plain.json"
  "$bin" run --seed "$s" --deadline-ms 100000 --json 2>/dev/null >"$out/deadline.json"
  python3 - "$out/plain.json" "$out/deadline.json" "$s" >>"$out/lines" <<'PY'
import json, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2]))
ok = lambda r: r["reached_goal"] and r["collisions"] == 0
print(sys.argv[3], int(ok(a)), int(ok(b)), a["total_reward"], b["total_reward"], int(a["actions"] == b["actions"]), b["holds"])
PY
done
echo "seed goal_plain goal_deadline reward_plain reward_deadline same_actions holds_with_deadline"
cat "$out/lines"
awk '{g1 += $2; g2 += $3; r1 += $4; r2 += $5; same += $6; holds += $7}
     END {printf "goal without collision: %d/%d plain, %d/%d with the deadline; mean reward %.3f plain, %.3f with it; ", g1, NR, g2, NR, r1 / NR, r2 / NR;
          printf "same actions on %d/%d seeds; %d holds\n", same, NR, holds; exit (same == NR && holds == 0) ? 0 : 1}' "$out/lines"
