# Laser Tag through the command line (docs/laser-tag.md): `sextant problems`
# lists it with its profile; `plan --problem laser-tag` plans with its five
# actions (one more than the default profile holds) without allocating, a tag
# away from the opponent showing as about -10; the focused planner certifies
# the full planner's action and flies its mission; `run` flies the same
# actions for the same seed and ends at the tag; inputs it does not read are
# usage errors.
source "$(dirname "$0")/lib.sh"

small=(--depth 2 --obs-samples 3 --particles 40 --seed 2)

expect_exit 0 problems --json
json_get '[(p["profile"], p["max_particles"], p["commands"]) for p in d["problems"] if p["name"] == "laser-tag"][0] == ("laser-tag", 1000, ["plan", "run", "pil"])' \
  | grep -q True || fail "laser-tag: not listed with its profile"

for planner in full adaptive focused; do
  expect_exit 0 plan --problem laser-tag --planner "$planner" "${small[@]}" --json
  [[ "$(json_get 'd["heap_allocations"]')" == 0 ]] || fail "laser-tag $planner: planning allocated"
done
expect_exit 0 plan --problem laser-tag --planner full "${small[@]}" --json
json_get 'len(d["q"]) == 5 and d["q"][4] < min(d["q"][:4]) - 5 and d["action"] != 4' | grep -q True \
  || fail "laser-tag: five actions, a blind tag far below the moves: $(json_get 'd["q"]')"
expect_same_as_full laser-tag "${small[@]}"

# The mission: repeatable for a seed, and ended by the tag when it is shorter than --steps.
run_args=(run --problem laser-tag --planner full --depth 2 --obs-samples 4 --particles 100 --steps 60 --seed 5 --json)
expect_repeatable_run "${run_args[@]}"
python3 - "$SCRATCH/first.json" <<'PY' || fail "laser-tag run: not ended by the tag"
import json, sys
a = json.load(open(sys.argv[1]))
assert a["problem"] == "laser-tag" and 1 <= a["steps"] <= 60
if a["steps"] < 60:
    assert a["actions"][-1] == 4, a["actions"]
PY

expect_exit 2 plan --problem laser-tag --planner full --pomdp "$SEXTANT_SOURCE_DIR/examples/tiger.pomdp"
expect_contains "$SCRATCH/err" "laser-tag"
expect_exit 2 plan --problem laser-tag --planner full --particles 1001
expect_contains "$SCRATCH/err" "--particles: at most 1000"
