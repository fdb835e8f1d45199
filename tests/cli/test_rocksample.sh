# RockSample through the command line (docs/rocksample.md): `plan --problem
# rocksample` and `rocksample11` plan with every action of the standard maps
# (13 and 16, more than the default profile holds), the walls and sampling
# off a rock show as -100 in the estimates, `run` flies the mission with the
# same actions for the same seed, and inputs RockSample does not read are
# usage errors.
source "$(dirname "$0")/lib.sh"

small=(--depth 1 --obs-samples 2 --particles 20 --seed 2)

expect_exit 0 problems
for name in rocksample rocksample11 rocksample-east rocksample11-east rocksample-tours rocksample11-tours; do expect_contains "$SCRATCH/out" "$name"; done

# From the start (0, 3): west is the wall (-100), sample has no rock (-100);
# the other actions are worth the leaf value, far above.
expect_exit 0 plan --problem rocksample --planner full "${small[@]}" --json
json_get 'len(d["q"]) == 13' | grep -q True || fail "rocksample: 13 actions expected, q = $(json_get 'd["q"]')"
json_get 'd["q"][3] < min(d["q"][0], d["q"][2]) - 90 and d["q"][4] < d["q"][2] - 90' | grep -q True \
  || fail "rocksample: the wall and the empty sample should cost 100: $(json_get 'd["q"]')"
[[ "$(json_get 'd["heap_allocations"]')" == 0 ]] || fail "rocksample: planning allocated"
expect_exit 0 plan --problem rocksample --planner adaptive "${small[@]}" --json
json_get 'len(d["ub"]) == 13 and d["action"] not in (3, 4)' | grep -q True \
  || fail "rocksample adaptive: $(json_get 'd["action"], d["ub"]')"
expect_exit 0 plan --problem rocksample11 --planner full "${small[@]}" --json
json_get 'len(d["q"]) == 16' | grep -q True || fail "rocksample11: 16 actions expected"

# The mission: the same seed gives the same actions; it never runs past the exit.
run_args=(run --problem rocksample-east --planner full --depth 2 --obs-samples 2 --particles 20 --steps 20 --seed 4 --json)
expect_repeatable_run "${run_args[@]}"
python3 - "$SCRATCH/first.json" <<'PY' || fail "rocksample run: past the exit"
import json, sys
a = json.load(open(sys.argv[1]))
assert a["problem"] == "rocksample-east" and 1 <= a["steps"] <= 20
# An episode that earned the exit's +10 ended with it.
if a["steps"] < 20:
    assert a["actions"][-1] == 2, a["actions"]
PY

# The tours at the leaves (tour_family.hpp): every action is worth at least
# what it is worth with always-east's leaf, a check more, and adaptive and
# full agree; the focused planner, whose bounds cover the family, certifies
# the full planner's action and flies its mission.
expect_exit 0 plan --problem rocksample-east --planner full "${small[@]}" --json
cp "$SCRATCH/out" "$SCRATCH/east.json"
expect_exit 0 plan --problem rocksample-tours --planner full "${small[@]}" --json
[[ "$(json_get 'd["heap_allocations"]')" == 0 ]] || fail "rocksample-tours: planning allocated"
python3 - "$SCRATCH/east.json" "$SCRATCH/out" <<'PY' || fail "rocksample-tours: the tours should raise the estimates"
import json, sys
east = json.load(open(sys.argv[1]))["q"]; tours = json.load(open(sys.argv[2]))["q"]
assert len(tours) == 13 and all(t >= e - 1e-9 for t, e in zip(tours, east)), (east, tours)
assert max(t - e for t, e in zip(tours[5:], east[5:])) > 1.0, (east, tours)
PY
expect_exit 0 plan --problem rocksample11-tours --planner full "${small[@]}" --json
json_get 'len(d["q"]) == 16' | grep -q True || fail "rocksample11-tours: 16 actions expected"
expect_same_as_full rocksample-tours "${small[@]}"
run_args=(run --problem rocksample-tours --planner full --depth 1 --obs-samples 16 --particles 20 --steps 40 --seed 3 --json)
expect_repeatable_run "${run_args[@]}"
python3 - "$SCRATCH/first.json" <<'PY' || fail "rocksample-tours run: another problem"
import json, sys
a = json.load(open(sys.argv[1]))
assert a["problem"] == "rocksample-tours"
PY

# Usage errors.
expect_exit 2 plan --problem rocksample --planner full --pomdp "$SEXTANT_SOURCE_DIR/examples/tiger.pomdp"
expect_exit 2 run --problem rocksample --scenario "$SEXTANT_SOURCE_DIR/examples/tiger.pomdp"
expect_exit 2 run --problem rocksample --deadline-ms 100
