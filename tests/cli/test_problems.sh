# Problems chosen by name (docs/cli.md): `sextant problems` lists them, and
# `plan --problem NAME` plans on each; beacon stays the default, so a command
# line without --problem gives the same numbers as one with --problem beacon;
# `--pomdp FILE` alone still means the tabular problem. Combinations that do
# not go together, and missions of problems without a closed loop, are usage
# errors (exit 2) that say why.
source "$(dirname "$0")/lib.sh"

small=(--depth 2 --obs-samples 8 --particles 8 --seed 3)
tiger="$SEXTANT_SOURCE_DIR/examples/tiger.pomdp"

expect_exit 0 problems
for name in beacon tabular tiger; do expect_contains "$SCRATCH/out" "$name"; done
expect_exit 0 problems --json
json_get '{p["name"] for p in d["problems"]} >= {"beacon", "tabular", "tiger"}' | grep -q True || fail "problem names"
json_get 'all(set(p) >= {"name", "summary", "inputs", "commands"} for p in d["problems"])' | grep -q True \
  || fail "problem keys"
json_get '[p["commands"] for p in d["problems"] if p["name"] == "beacon"][0] == ["plan", "run", "pil"]' \
  | grep -q True || fail "beacon flies missions"

# Each problem's planner profile sets how many observation samples and
# particles its commands take: listed, and anything larger is a usage error
# that names the flag and the profile, on every command that plans.
json_get '[(p["profile"], p["max_obs_samples"], p["max_particles"]) for p in d["problems"] if p["name"] == "tiger"][0] == ("default", 100, 100)' \
  | grep -q True || fail "tiger's capacity"
json_get '[(p["profile"], p["max_obs_samples"], p["max_particles"]) for p in d["problems"] if p["name"] == "rocksample-tours"][0] == ("rocksample-tours", 4000, 2048)' \
  | grep -q True || fail "rocksample-tours' capacity"
expect_exit 2 plan --problem tiger --planner full --obs-samples 101
expect_contains "$SCRATCH/err" "--obs-samples: at most 100"
expect_contains "$SCRATCH/err" "'default'"
expect_exit 2 run --problem lightdark --planner full --particles 101
expect_contains "$SCRATCH/err" "--particles: at most 100"
expect_exit 2 run --planner full --particles 101 --steps 1
expect_contains "$SCRATCH/err" "--particles: at most 100"
expect_exit 2 plan --problem rocksample-tours --planner full --obs-samples 4001
expect_contains "$SCRATCH/err" "--obs-samples: at most 4000"
expect_contains "$SCRATCH/err" "'rocksample-tours'"
expect_exit 2 bench suite --problems tiger --obs-samples 101
expect_contains "$SCRATCH/err" "at most 100 for problem tiger"
expect_exit 2 plan --problem tiger --planner full --particles 70000
expect_contains "$SCRATCH/err" "--particles"
# Every problem's `plan` refuses more particles than its profile holds
# before it builds its initial belief from them (no abort).
for name in tiger lightdark lightdark-policies lightdark2d lightdark2d-policies precise-beacon beacon; do
  expect_exit 2 plan --problem "$name" --planner full --particles 101
  expect_contains "$SCRATCH/err" "--particles: at most 100 for problem $name"
done
expect_exit 2 plan --pomdp "$tiger" --planner full --particles 101
expect_contains "$SCRATCH/err" "--particles: at most 100 for problem tabular"
expect_exit 2 plan --problem laser-tag --planner full --particles 1001
expect_contains "$SCRATCH/err" "--particles: at most 1000 for problem laser-tag"
expect_exit 0 run --problem rocksample-tours --profile mcu --particles 5000 --steps 1
# RockSample's profile takes the suite's C = 4000 on the exact belief (N = 256).
expect_exit 0 plan --problem rocksample-tours --planner full --depth 1 --obs-samples 4000 --particles 256 --json
[[ "$(json_get 'd["heap_allocations"]')" == 0 ]] || fail "rocksample-tours at C = 4000: planning allocated"

# Beacon is the default: the same session with or without --problem beacon.
for planner in full adaptive; do
  expect_exit 0 plan --planner "$planner" "${small[@]}" --json
  cp "$SCRATCH/out" "$SCRATCH/default.json"
  expect_exit 0 plan --problem beacon --planner "$planner" "${small[@]}" --json
  python3 - "$SCRATCH/default.json" "$SCRATCH/out" <<'PY' || fail "--problem beacon differs from the default ($planner)"
import json, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2]))
for k in ("action", "q", "ub", "lb", "total_nodes", "original_nodes"):
    assert a.get(k) == b.get(k), (k, a.get(k), b.get(k))
PY
done

# --pomdp alone is the tabular problem.
expect_exit 0 plan --planner full --pomdp "$tiger" "${small[@]}" --json
cp "$SCRATCH/out" "$SCRATCH/pomdp.json"
expect_exit 0 plan --problem tabular --planner full --pomdp "$tiger" "${small[@]}" --json
python3 - "$SCRATCH/pomdp.json" "$SCRATCH/out" <<'PY' || fail "--problem tabular differs from --pomdp alone"
import json, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2]))
assert a["q"] == b["q"] and a["action"] == b["action"]
PY

# Tiger through its hand-written model: listening is optimal two levels deep
# (Q*(listen) = 2.31 against -46.9 for opening a door).
expect_exit 0 plan --problem tiger --planner full --depth 2 --obs-samples 40 --particles 40 --json
[[ "$(json_get 'd["action"]')" == 0 ]] || fail "tiger: listen expected, got $(json_get 'd["action"]')"
json_get 'len(d["q"]) == 3 and d["q"][0] > d["q"][1] + 10 and d["q"][0] > d["q"][2] + 10' | grep -q True \
  || fail "tiger: Q estimates $(json_get 'd["q"]')"
expect_exit 0 plan --problem tiger --planner adaptive --depth 2 --obs-samples 10 --particles 10 --json
[[ "$(json_get 'd["certified"]')" == True ]] || fail "tiger: adaptive should certify listen"

# Usage errors, each saying why.
expect_exit 2 plan --problem nowhere --planner full
expect_exit 2 plan --problem tabular --planner full
expect_contains "$SCRATCH/err" "needs a Cassandra .POMDP file"
expect_exit 2 plan --problem beacon --planner full --pomdp "$tiger"
expect_exit 2 plan --problem tiger --planner full --pomdp "$tiger"
expect_exit 2 run --problem tiger --out "$SCRATCH/plots"
expect_contains "$SCRATCH/err" "writes no plots"
expect_exit 2 run --problem tiger --deadline-ms 50
expect_contains "$SCRATCH/err" "simulated time"
expect_exit 2 run --problem tabular
expect_contains "$SCRATCH/err" "needs a Cassandra .POMDP file"
expect_exit 2 run --problem tiger --dropout 0.5
expect_contains "$SCRATCH/err" "unfaulted"
expect_exit 2 pil --problem tabular --target native
expect_contains "$SCRATCH/err" "problems with one: beacon, tiger, lightdark"

# A mission on a board whose world is the model (the firmware's mission loop,
# cli/model_run.hpp): tiger and tabular fly `run`; the same seed gives the
# same actions, and the Tiger's robot listens before it opens a door.
expect_exit 0 problems --json
json_get '[p["commands"] for p in d["problems"] if p["name"] == "tiger"][0] == ["plan", "run", "pil"]' \
  | grep -q True || fail "tiger flies run and pil"
json_get '[p["commands"] for p in d["problems"] if p["name"] == "tabular"][0] == ["plan", "run"]' | grep -q True \
  || fail "tabular flies run"
mission=(--depth 2 --obs-samples 10 --particles 30 --seed 5 --steps 8 --json)
expect_exit 0 run --problem tiger "${mission[@]}"
cp "$SCRATCH/out" "$SCRATCH/tiger_run.json"
expect_exit 0 run --problem tiger "${mission[@]}"
cmp -s <(json_get 'd["actions"]') <(python3 -c "import json; print(json.load(open('$SCRATCH/tiger_run.json'))['actions'])") \
  || fail "tiger run: not reproducible"
json_get 'd["steps"] == 8 and all(a in (0, 1, 2) for a in d["actions"]) and d["actions"][0] == 0' | grep -q True \
  || fail "tiger run: actions $(json_get 'd["actions"]')"
# Each listen costs 1, each opened door gives +10 or -100.
json_get 'round(d["total_reward"] + d["actions"].count(0)) % 10 == 0' | grep -q True \
  || fail "tiger run: total reward $(json_get 'd["total_reward"]') for actions $(json_get 'd["actions"]')"
expect_exit 0 run --problem tabular --pomdp "$tiger" "${mission[@]}"
json_get 'd["problem"] == "tabular" and d["steps"] == 8' | grep -q True || fail "tabular run"
expect_exit 0 run --pomdp "$tiger" "${mission[@]}"
json_get 'd["problem"] == "tabular"' | grep -q True || fail "--pomdp alone runs the tabular problem"

# A model larger than the profile holds is a bad input file (3) naming the field.
printf 'discount: 0.9\nvalues: reward\nstates: 2\nactions: 5\nobservations: 1\nT: * : * : * 0.5\nO: * : * : * 1\nR: * : * : * : * 1\n' \
  >"$SCRATCH/five.pomdp"
expect_exit 3 plan --planner full --pomdp "$SCRATCH/five.pomdp"
expect_contains "$SCRATCH/err" "five.pomdp: actions: expected at most 4"
