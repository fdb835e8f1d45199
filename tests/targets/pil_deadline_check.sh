#!/usr/bin/env bash
# A planning deadline on the M7 image (sextant pil --deadline-ms), on its
# board timer under qemu's -icount: a deadline shorter than a session ends
# every session early (each is cut at its first deadline check past the
# deadline: never before it, and well short of the untimed session), the
# robot still acts every cycle (never holds), and a deadline that no session
# reaches leaves the mission's actions as they are without one. Exits 77
# (ctest: skipped) when the host's sextant is not built.
#   pil_deadline_check.sh SEXTANT IMAGE
sextant=$1
image=$2
source "$(dirname "$0")/lib.sh"
skip_unless_built "$sextant" "host sextant" host-debug
flags=(--target mps2-an500 --firmware "$image" --seed 3 --steps 14 --json)
"$sextant" pil "${flags[@]}" >"$scratch/none.json"
"$sextant" pil "${flags[@]}" --deadline-ms 0.3 >"$scratch/short.json"
"$sextant" pil "${flags[@]}" --deadline-ms 1000 >"$scratch/long.json"
python3 - "$scratch/none.json" "$scratch/short.json" "$scratch/long.json" <<'PY'
import json, sys
none, short, long_ = (json.load(open(p)) for p in sys.argv[1:4])
untimed, cut = none["instructions_per_plan"], short["instructions_per_plan"]
deadline_instructions = 300 * cut["resolution"]  # 0.3 ms = 300 us of virtual time
# The untimed sessions are longer than the deadline, or the test shows nothing.
assert untimed["median"] > 1.5 * deadline_instructions, untimed
assert none["plan_time_us"]["deadline_reached"] == 0, none["plan_time_us"]
# Every session of the short run ended by the deadline, not before it, and shorter than untimed.
times = short["plan_time_us"]
assert times["sessions"] == short["steps"] > 0 and times["deadline_reached"] == times["sessions"], times
assert times["median"] >= 300, times
assert cut["max"] < untimed["median"], (cut, untimed)
# Never a hold: the planner's best action so far is commanded.
assert short["holds"] == 0 and all(a >= 0 for a in short["actions"]), short["actions"]
# A deadline nobody reaches changes nothing.
assert long_["plan_time_us"]["deadline_reached"] == 0, long_["plan_time_us"]
assert long_["actions"] == none["actions"] and long_["total_reward"] == none["total_reward"], (long_, none)
print(f"ok: with a 0.3 ms deadline {times['sessions']} sessions of median {cut['median']:.0f} and max "
      f"{cut['max']:.0f} instructions (untimed: {untimed['median']:.0f}), no hold; 1000 ms: the same actions")
PY
