# Light-dark in two dimensions through the command line (docs/lightdark2d.md):
# `problems` lists both variants; `plan` plans without allocating, and with
# the frontier policies values walking east (toward the light) above walking
# north (straight at the wall's gap) from the start belief; `run` flies the
# mission, repeatably for a seed, and stops once the goal or a collision has
# ended it; `bench suite --problems lightdark2d` gives its rows with success
# and collisions; inputs it does not read are usage errors; and the focused
# planner, whose bounds cover the policies, takes the full planner's actions.
source "$(dirname "$0")/lib.sh"

small=(--depth 2 --obs-samples 4 --particles 40 --seed 2)

expect_exit 0 problems
expect_contains "$SCRATCH/out" "lightdark2d"
expect_contains "$SCRATCH/out" "lightdark2d-policies"

expect_exit 0 plan --problem lightdark2d --planner full "${small[@]}" --json
json_get 'len(d["q"]) == 4 and 0 <= d["action"] < 4' | grep -q True || fail "lightdark2d: $(json_get 'd["q"]')"
[[ "$(json_get 'd["heap_allocations"]')" == 0 ]] || fail "lightdark2d: planning allocated"
# Action 0 is east, 1 north.
expect_exit 0 plan --problem lightdark2d-policies --planner full "${small[@]}" --json
json_get 'd["q"][0] > d["q"][1] and d["action"] == 0' | grep -q True ||
  fail "lightdark2d-policies: east is not valued above north at b0: $(json_get 'd["q"]')"
[[ "$(json_get 'd["heap_allocations"]')" == 0 ]] || fail "lightdark2d-policies: planning allocated"
expect_exit 0 plan --problem lightdark2d-policies --planner adaptive "${small[@]}" --json
json_get 'all(l <= u for l, u in zip(d["lb"], d["ub"]))' | grep -q True ||
  fail "lightdark2d-policies adaptive: lb above ub: $(json_get 'd["lb"], d["ub"]')"

# The mission: the same seed gives the same actions; a mission ended by the
# goal (+100) or a collision (-100) stops there.
run_args=(run --problem lightdark2d-policies --planner adaptive --depth 2 --obs-samples 4 --particles 50 --steps 40
  --seed 3 --json)
expect_repeatable_run "${run_args[@]}"
python3 - "$SCRATCH/first.json" <<'PY' || fail "lightdark2d run: past its end"
import json, sys
a = json.load(open(sys.argv[1]))
assert a["problem"] == "lightdark2d-policies" and 1 <= a["steps"] <= 40, a
assert all(0 <= x < 4 for x in a["actions"]), a["actions"]
assert a["actions"][0] == 0, a["actions"]  # toward the light first
# At most one event (+100 or -100) and -1 per other step.
assert -100 - 40 <= a["total_reward"] <= 100, a
if a["steps"] < 40:
    assert abs(abs(a["total_reward"] + a["steps"] - 1) - 100) < 1e-9, a
PY
expect_exit 0 run --problem lightdark2d --planner adaptive --depth 1 --obs-samples 2 --particles 20 --steps 5 --json
json_get 'd["problem"] == "lightdark2d" and 1 <= d["steps"] <= 5' | grep -q True || fail "lightdark2d run: $(cat "$SCRATCH/out")"

# The suite: the plain rows, the "+h" and the "+p" ones, with success and collisions.
expect_exit 0 bench suite --problems lightdark2d --episodes 3 --depth 1 --obs-samples 2 --particles 10 \
  --max-iterations 20 --max-steps 10 --seed 4 --json
python3 - "$SCRATCH/out" <<'PY' || fail "lightdark2d suite rows"
import json, sys
rows = json.load(open(sys.argv[1]))["rows"]
assert [r["planner"] for r in rows] == ["adaptive", "full", "focused", "qmdp", "open-loop", "random", "adaptive+h", "qmdp+h",
                                        "open-loop+h", "adaptive+p", "full+p", "focused+p"], rows
for r in rows:
    assert r["problem"] == "lightdark2d" and r["episodes"] == 3, r
    assert 0 <= r["success_rate"] <= 1 and isinstance(r["collisions"], int) and 0 <= r["collisions"] <= 3, r
    assert r["success_rate"] * 3 + r["collisions"] <= 3 + 1e-9, r  # an episode ends at its event
    assert -100 <= r["mean_return"] <= 100 and 1 <= r["mean_steps"] <= 10, r
PY

# Usage errors.
expect_exit 2 plan --problem lightdark2d --planner full --pomdp "$SEXTANT_SOURCE_DIR/examples/tiger.pomdp"
expect_contains "$SCRATCH/err" "lightdark2d"
expect_exit 2 run --problem lightdark2d --scenario "$SEXTANT_SOURCE_DIR/examples/beacon-default.json"
expect_exit 2 run --problem lightdark2d --deadline-ms 100
expect_same_as_full lightdark2d-policies "${small[@]}"
echo "cli_test_lightdark2d: ok"
