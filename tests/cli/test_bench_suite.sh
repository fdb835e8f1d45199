# `sextant bench suite` (docs/cli.md): its options are validated with exit 2
# and a message naming the option; a tiny suite run prints one row per
# problem and planner, in the table and in JSON, the same numbers for the
# same seed and others for another seed; --out writes the charts.
source "$(dirname "$0")/lib.sh"

# Depth 1: a depth-2 tree has 13 C times RockSample's leaves, each valuing the
# tours in any order (a programme over the visited sets); the suite's contract
# does not depend on the depth, and the planners' own tests cover deeper trees.
tiny=(--episodes 3 --depth 1 --obs-samples 4 --particles 10 --max-iterations 20 --max-steps 8)

# Validation: each bad value is a usage error naming what is wrong.
expect_exit 2 bench suite --problems nosuch
expect_contains "$SCRATCH/err" "--problems"
expect_contains "$SCRATCH/err" "nosuch"
expect_exit 2 bench suite --problems beacon
expect_contains "$SCRATCH/err" "not in the suite"
expect_exit 2 bench suite --problems lightdark,
expect_exit 2 bench suite --planners adaptive,nosuch
expect_contains "$SCRATCH/err" "--planners"
expect_exit 2 bench suite --episodes 0
expect_contains "$SCRATCH/err" "--episodes"
expect_exit 2 bench suite --budget-ms nan
expect_contains "$SCRATCH/err" "--budget-ms"
expect_exit 2 bench suite --budget-ms -1
expect_exit 2 bench suite --depth 5
expect_contains "$SCRATCH/err" "--depth"
expect_exit 2 bench suite --particles 101
expect_exit 2 bench suite --seed -1
expect_contains "$SCRATCH/err" "--seed"
expect_exit 0 bench suite --help
expect_contains "$SCRATCH/out" "paired seeds"
expect_exit 0 bench --help
expect_contains "$SCRATCH/out" "suite"

# A tiny run: every planner on every problem of the suite, as a table.
expect_exit 0 bench suite "${tiny[@]}" --seed 5
for planner in adaptive full focused qmdp open-loop random; do
  expect_contains "$SCRATCH/out" "| lightdark | $planner |"
  expect_contains "$SCRATCH/out" "| tiger | $planner |"
  expect_contains "$SCRATCH/out" "| precise-beacon | $planner |"
  expect_contains "$SCRATCH/out" "| rocksample | $planner |"
  expect_contains "$SCRATCH/out" "| lightdark2d | $planner |"
  expect_contains "$SCRATCH/out" "| laser-tag | $planner |"
done
for planner in adaptive+t full+t focused+t; do expect_contains "$SCRATCH/out" "| rocksample | $planner |"; done
for planner in adaptive+h qmdp+h open-loop+h adaptive+p full+p focused+p; do expect_contains "$SCRATCH/out" "| lightdark | $planner |"; done
expect_contains "$SCRATCH/err" "suite: lightdark / adaptive: 3/3 episodes"

# JSON: one row per problem and planner with the documented keys; success
# only where the problem defines it; the same seed gives the same returns.
expect_exit 0 bench suite "${tiny[@]}" --seed 5 --json
cp "$SCRATCH/out" "$SCRATCH/first.json"
python3 - "$SCRATCH/first.json" <<'PY' || fail "suite JSON"
import json, math, sys
d = json.load(open(sys.argv[1]))
assert d["benchmark"] == "suite" and d["episodes"] == 3 and d["seed"] == 5, d
rows = d["rows"]
planners = ["adaptive", "full", "focused", "qmdp", "open-loop", "random"]
assert [(r["problem"], r["planner"]) for r in rows] == [("tiger", q) for q in planners] + [
    ("lightdark", q) for q in planners + ["adaptive+h", "qmdp+h", "open-loop+h", "adaptive+p", "full+p", "focused+p"]] + [
    ("rocksample", q) for q in planners + ["adaptive+t", "full+t", "focused+t"]] + [
    ("precise-beacon", q) for q in planners] + [
    ("lightdark2d", q) for q in planners + ["adaptive+h", "qmdp+h", "open-loop+h", "adaptive+p", "full+p", "focused+p"]] + [
    ("laser-tag", q) for q in planners], rows
keys = {"problem", "planner", "episodes", "mean_return", "ci95", "success_rate", "success_ci95", "collisions", "mean_steps",
        "median_step_s", "p99_step_s", "memory_bytes", "depth", "obs_samples", "particles", "max_iterations",
        "max_steps", "returns"}
for r in rows:
    assert set(r) == keys, set(r) ^ keys
    assert r["episodes"] == 3 and r["ci95"] >= 0 and r["memory_bytes"] > 0
    # Each episode's return, in episode order: their mean is the row's.
    assert len(r["returns"]) == 3 and abs(sum(r["returns"]) / 3 - r["mean_return"]) < 1e-9, r
    assert 0 <= r["median_step_s"] <= r["p99_step_s"]
    if r["success_rate"] is None:
        assert r["success_ci95"] is None
    else:
        p = r["success_rate"]
        assert abs(r["success_ci95"] - 1.96 * math.sqrt(p * (1 - p) / 3)) < 1e-12, r
    if r["problem"] in ("precise-beacon", "lightdark2d"):
        # The goal or the wall ends an episode: at most one of them each.
        assert 0 <= r["success_rate"] <= 1 and 0 <= r["collisions"] <= 3 and 1 <= r["mean_steps"] <= 8
        continue
    assert r["collisions"] is None
    if r["problem"] == "rocksample":
        # The exit ends an episode; no success is defined.
        assert r["success_rate"] is None and 1 <= r["mean_steps"] <= 8
        continue
    if r["problem"] == "laser-tag":
        # The tag ends an episode and is its success; a return is at least
        # 8 steps' worth of -10 and at most one tag's +10.
        assert 0 <= r["success_rate"] <= 1 and 1 <= r["mean_steps"] <= 8 and -80 <= r["mean_return"] <= 10
        continue
    if r["problem"] == "lightdark":
        assert 0 <= r["success_rate"] <= 1 and 1 <= r["mean_steps"] <= 8
        # Returns of light-dark lie in [-10, 10]: one declaration at most, discounted.
        assert -10 <= r["mean_return"] <= 10
    else:
        assert r["success_rate"] is None and r["mean_steps"] == 8
PY
expect_exit 0 bench suite "${tiny[@]}" --seed 5 --json
python3 - "$SCRATCH/first.json" "$SCRATCH/out" <<'PY' || fail "the same seed gave other returns"
import json, sys
a = json.load(open(sys.argv[1]))["rows"]; b = json.load(open(sys.argv[2]))["rows"]
assert [r["mean_return"] for r in a] == [r["mean_return"] for r in b]
PY
# toolchain/paired_returns.py pairs two rows' episodes: a row against itself
# differs by nothing; against another planner by the mean of the differences;
# a row the file lacks is an error that names it.
paired="$SEXTANT_SOURCE_DIR/toolchain/paired_returns.py"
python3 "$paired" "$SCRATCH/first.json" "$SCRATCH/out" --problem tiger --planner full > "$SCRATCH/paired" \
  || fail "paired_returns.py on two runs of one seed"
grep -q "B - A: +0.000 +- 0.000 (95%, 3 paired episodes, 3 with equal returns)" "$SCRATCH/paired" \
  || fail "paired_returns.py: the same row should differ by nothing: $(cat "$SCRATCH/paired")"
python3 "$paired" "$SCRATCH/first.json" "$SCRATCH/first.json" --problem tiger --planner random --planner-b full \
  > "$SCRATCH/paired" || fail "paired_returns.py on two planners"
python3 - "$SCRATCH/first.json" "$SCRATCH/paired" <<'PY' || fail "paired_returns.py: another mean difference"
import json, re, sys
rows = {r["planner"]: r for r in json.load(open(sys.argv[1]))["rows"] if r["problem"] == "tiger"}
diff = sum(b - a for a, b in zip(rows["random"]["returns"], rows["full"]["returns"])) / 3
m = re.search(r"B - A: ([-+][0-9.]+)", open(sys.argv[2]).read())
assert m and abs(float(m.group(1)) - diff) < 5e-4, (m, diff)
PY
if python3 "$paired" "$SCRATCH/first.json" "$SCRATCH/first.json" --problem tiger --planner nosuch 2> "$SCRATCH/err"; then
  fail "paired_returns.py accepted a planner the file lacks"
fi
expect_contains "$SCRATCH/err" "nosuch"

# Another seed gives other worlds.
expect_exit 0 bench suite "${tiny[@]}" --seed 6 --json --problems tiger --planners random
python3 - "$SCRATCH/first.json" "$SCRATCH/out" <<'PY' || fail "--seed 6 gave the worlds of --seed 5"
import json, sys
a = [r for r in json.load(open(sys.argv[1]))["rows"] if r["problem"] == "tiger" and r["planner"] == "random"][0]
b = json.load(open(sys.argv[2]))["rows"][0]
assert a["mean_return"] != b["mean_return"], (a, b)
PY

# --problems and --planners select; --out writes one chart per problem.
expect_exit 0 bench suite "${tiny[@]}" --seed 5 --problems lightdark --planners qmdp,random --out "$SCRATCH/charts" --json
json_get '[r["planner"] for r in d["rows"]] == ["qmdp", "random", "qmdp+h"]' \
  | grep -q True || fail "--problems/--planners selection"
[[ -s "$SCRATCH/charts/suite_lightdark.svg" ]] || fail "no suite_lightdark.svg"
expect_contains "$SCRATCH/charts/suite_lightdark.svg" "<svg"
expect_contains "$SCRATCH/charts/suite_lightdark.svg" "qmdp"
[[ ! -e "$SCRATCH/charts/suite_tiger.svg" ]] || fail "a chart for a problem not run"
echo "cli_test_bench_suite: ok"
