# Precise beacon navigation through the command line (docs/precise-beacon.md):
# `problems` lists it; `plan --problem precise-beacon` plans with all 9
# actions (more than the default profile holds) without allocating, and from
# the start east is worth more than west; `run` flies the mission, repeatably
# for a seed, and stops once the goal or the wall has ended it; `bench suite`
# gives its five rows with success and collisions; inputs it does not read
# are usage errors.
source "$(dirname "$0")/lib.sh"

small=(--depth 1 --obs-samples 2 --particles 20 --seed 2)

expect_exit 0 problems
expect_contains "$SCRATCH/out" "precise-beacon"

expect_exit 0 plan --problem precise-beacon --planner full "${small[@]}" --json
json_get 'len(d["q"]) == 9' | grep -q True || fail "precise-beacon: 9 actions expected, q = $(json_get 'd["q"]')"
# Action 0 is east (towards the gap and the goal), 2 is west.
json_get 'd["q"][0] > d["q"][2]' | grep -q True || fail "precise-beacon: east should beat west: $(json_get 'd["q"]')"
[[ "$(json_get 'd["heap_allocations"]')" == 0 ]] || fail "precise-beacon: planning allocated"
expect_exit 0 plan --problem precise-beacon --planner adaptive "${small[@]}" --json
json_get 'len(d["ub"]) == 9 and 0 <= d["action"] < 9' | grep -q True \
  || fail "precise-beacon adaptive: $(json_get 'd["action"], d["ub"]')"

# The mission: the same seed gives the same actions; a mission ended by the
# goal (+100) or the wall (-100) stops there.
run_args=(run --problem precise-beacon --planner adaptive --depth 2 --obs-samples 3 --particles 30 --steps 30 --seed 3
  --json)
expect_repeatable_run "${run_args[@]}"
python3 - "$SCRATCH/first.json" <<'PY' || fail "precise-beacon run: past its end"
import json, sys
a = json.load(open(sys.argv[1]))
assert a["problem"] == "precise-beacon" and 1 <= a["steps"] <= 30, a
assert all(0 <= x < 9 for x in a["actions"]), a["actions"]
# At most one event (+100 or -100) and -1 per other step.
assert -100 - 30 <= a["total_reward"] <= 100, a
if a["steps"] < 30:
    assert abs(abs(a["total_reward"] + a["steps"] - 1) - 100) < 1e-9, a
PY

# The suite: six rows, success and collisions counted.
expect_exit 0 bench suite --problems precise-beacon --episodes 3 --depth 2 --obs-samples 2 --particles 10 \
  --max-iterations 20 --max-steps 10 --seed 4 --json
python3 - "$SCRATCH/out" <<'PY' || fail "precise-beacon suite rows"
import json, sys
rows = json.load(open(sys.argv[1]))["rows"]
assert [r["planner"] for r in rows] == ["adaptive", "full", "focused", "qmdp", "open-loop", "random"], rows
for r in rows:
    assert r["problem"] == "precise-beacon" and r["episodes"] == 3, r
    assert 0 <= r["success_rate"] <= 1 and isinstance(r["collisions"], int) and 0 <= r["collisions"] <= 3, r
    assert r["success_rate"] * 3 + r["collisions"] <= 3 + 1e-9, r  # an episode ends at its event
    assert -100 <= r["mean_return"] <= 100 and 1 <= r["mean_steps"] <= 10, r
PY

# Usage errors.
expect_exit 2 plan --problem precise-beacon --planner full --pomdp "$SEXTANT_SOURCE_DIR/examples/tiger.pomdp"
expect_contains "$SCRATCH/err" "precise-beacon"
expect_exit 2 run --problem precise-beacon --scenario "$SEXTANT_SOURCE_DIR/examples/beacon-default.json"
expect_exit 2 run --problem precise-beacon --deadline-ms 100
echo "cli_test_precise_beacon: ok"
