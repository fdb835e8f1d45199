# `--planner focused` (docs/cli.md, docs/algorithm.md section 10): its JSON
# keys, its bounds containing the full planner's estimates for the same
# options and seed (and a certified action equal to the full planner's), a
# deadline that still yields an action, and the missions of `run`.
source "$(dirname "$0")/lib.sh"

small=(--depth 2 --obs-samples 8 --particles 8 --seed 3)

expect_exit 0 plan --planner full "${small[@]}" --json
cp "$SCRATCH/out" "$SCRATCH/full.json"
expect_exit 0 plan --planner focused "${small[@]}" --json
json_get 'set(d) >= {"planner","action","certified","regret_bound","ub","lb","bounds","nodes_expanded","exact_leaf_nodes","opened_posteriors","trials","heap_allocations","memory_bytes"}' \
  | grep -q True || fail "focused keys"
json_get 'd["planner"] == "focused" and d["heap_allocations"] == 0' | grep -q True || fail "focused planner / heap"
python3 - "$SCRATCH/full.json" "$SCRATCH/out" <<'PY' || fail "focused bounds do not contain the full planner's q"
import json, sys
f = json.load(open(sys.argv[1])); o = json.load(open(sys.argv[2]))
assert all(lb <= q <= ub for lb, q, ub in zip(o["lb"], f["q"], o["ub"])), (o["lb"], f["q"], o["ub"])
assert o["certified"] and o["action"] == f["action"], (o["certified"], o["action"], f["action"])
PY

# The same on a discrete POMDP (Tiger's rewards depend on the action).
tiger=(--pomdp "$SEXTANT_SOURCE_DIR/examples/tiger.pomdp" --depth 2 --obs-samples 6 --particles 6 --seed 5)
expect_exit 0 plan --planner full "${tiger[@]}" --json
cp "$SCRATCH/out" "$SCRATCH/full.json"
expect_exit 0 plan --planner focused "${tiger[@]}" --json
python3 - "$SCRATCH/full.json" "$SCRATCH/out" <<'PY' || fail "tiger: focused bounds"
import json, sys
f = json.load(open(sys.argv[1])); o = json.load(open(sys.argv[2]))
assert all(lb <= q <= ub for lb, q, ub in zip(o["lb"], f["q"], o["ub"])), (o["lb"], f["q"], o["ub"])
assert not o["certified"] or o["action"] == f["action"]
PY

# A deadline ends the session with an action and its regret bound, never without one.
expect_exit 0 plan --planner focused --seed 2 --deadline-ms 0.01 --json
json_get '0 <= d["action"] < 4 and d["outcome"] in ("deadline", "separated") and d["regret_bound"] is not None' \
  | grep -q True || fail "deadline result"

# run: the beacon mission and a model-world mission.
expect_exit 0 run --planner focused "${small[@]}" --steps 3 --json
json_get 'd["firmware"]["planner"] == "focused" and d["steps"] == len(d["actions"]) and -1 not in d["actions"]' \
  | grep -q True || fail "run with the focused planner"
expect_exit 0 run --problem tiger --planner focused --steps 3 --depth 2 --obs-samples 6 --particles 6 --json
json_get 'd["planner"] == "focused" and len(d["actions"]) == 3' | grep -q True || fail "tiger run"
