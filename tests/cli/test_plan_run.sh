# `sextant plan` and `sextant run`: the JSON contract of docs/cli.md, the adaptive
# planner at tau_Z reproducing the full one, the --out files, and the exit
# codes for bad input (3) and usage errors (2). Small trees keep it quick.
source "$(dirname "$0")/lib.sh"

small=(--depth 2 --obs-samples 8 --particles 8 --seed 3)

expect_exit 0 plan --planner full "${small[@]}" --json
[[ "$(json_get 'd["planner"]')" == full ]] || fail "planner key"
json_get 'len(d["q"]) == 4 and 0 <= d["action"] < 4 and d["time_s"] >= 0' | grep -q True || fail "full keys"
json_get 'd["heap_allocations"] == 0 and d["memory_bytes"] > 0' | grep -q True || fail "heap/memory keys"
cp "$SCRATCH/out" "$SCRATCH/full.json"

# tau_Z: every node original -> the same numbers as the full planner, exactly.
expect_exit 0 plan --planner adaptive "${small[@]}" --initial-original-fraction 1 --json
python3 - "$SCRATCH/full.json" "$SCRATCH/out" <<'PY' || fail "adaptive at tau_Z differs from full"
import json, sys
f = json.load(open(sys.argv[1])); a = json.load(open(sys.argv[2]))
assert a["ub"] == f["q"] and a["lb"] == f["q"], (a["ub"], a["lb"], f["q"])
assert a["action"] == f["action"]
PY

expect_exit 0 plan --planner adaptive "${small[@]}" --strategy gap --initial-original-fraction 0 --json
json_get 'set(d) >= {"planner","action","certified","regret_bound","time_s","iterations","memory_bytes","heap_allocations"}' \
  | grep -q True || fail "adaptive keys"
json_get 'd["iterations"][0]["original_nodes"] == 0' | grep -q True || fail "tau_O is iteration 0"
json_get 'all(set(it) >= {"ub","lb","original_nodes","time_s"} for it in d["iterations"])' | grep -q True \
  || fail "iteration keys"
expect_exit 0 plan --planner adaptive "${small[@]}" --lb-rule paper
expect_contains "$SCRATCH/out" "not certified"

# A discrete POMDP through the tabular generative model.
expect_exit 0 plan --planner adaptive --pomdp "$SEXTANT_SOURCE_DIR/examples/tiger.pomdp" --depth 2 --obs-samples 10 \
  --particles 10 --json
json_get '0 <= d["action"] < 3' | grep -q True || fail "tiger action"

# run: the mission, its JSON and its files.
expect_exit 0 run --planner adaptive "${small[@]}" --steps 3 --out "$SCRATCH/run" --json
json_get 'set(d) >= {"reached_goal","collisions","steps","total_reward","planning_time_s","actions"}' | grep -q True \
  || fail "run keys"
json_get 'd["steps"] == len(d["actions"]) <= 3' | grep -q True || fail "run steps"
expect_contains "$SCRATCH/err" "step 1/3"
for f in trajectory.csv trajectory.svg bounds.svg; do [[ -s "$SCRATCH/run/$f" ]] || fail "missing $f"; done
expect_contains "$SCRATCH/run/trajectory.csv" "step,action,true_x,true_y"
expect_contains "$SCRATCH/run/trajectory.svg" "<svg"

# Bad input: exit 3 naming the file and field; usage errors: exit 2.
bad="$SEXTANT_SOURCE_DIR/tests/data/scenarios/bad/negative_radius.json"
expect_exit 3 plan --planner full --scenario "$bad"
expect_contains "$SCRATCH/err" "obstacles[2].radius"
expect_exit 3 run --scenario "$SEXTANT_SOURCE_DIR/tests/data/scenarios/bad/unknown_key.json"
expect_contains "$SCRATCH/err" "unknown key"
expect_exit 2 plan --planner sideways
expect_exit 2 plan --planner full --obs-samples 0
expect_exit 2 run --steps 0
expect_exit 0 plan --help
