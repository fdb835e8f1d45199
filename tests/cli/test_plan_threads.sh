# `sextant plan --threads N`: every thread count plans the same session (the
# JSON is the same but for the times and `threads`, which says how many
# planned), on the three planners and on a model other than beacon; planning with
# threads allocates nothing; counts outside [1, 64] are usage errors (2).
source "$(dirname "$0")/lib.sh"

compare() {
  python3 - "$@" <<'PY'
import json, sys
runs = [json.load(open(p)) for p in sys.argv[1:]]
def strip(j):
    j = dict(j)
    for key in ("time_s", "threads"):
        j.pop(key, None)
    for it in j.get("iterations", []):
        it.pop("time_s", None)
    return j
first = strip(runs[0])
for path, run in zip(sys.argv[1:], runs):
    assert strip(run) == first, path
    assert run["heap_allocations"] == 0, path
print([r["threads"] for r in runs])
PY
}

for planner in adaptive full; do
  files=()
  for n in 1 2 3 8; do
    expect_exit 0 plan --planner "$planner" --depth 3 --obs-samples 8 --particles 10 --threads "$n" --json
    expect_contains "$SCRATCH/out" "\"threads\":$n"
    cp "$SCRATCH/out" "$SCRATCH/$planner-$n.json"
    files+=("$SCRATCH/$planner-$n.json")
  done
  compare "${files[@]}" || fail "plan --planner $planner: the thread counts disagree"
done

expect_exit 0 plan --problem tiger --planner adaptive --depth 3 --obs-samples 10 --particles 30 --threads 1 --json
cp "$SCRATCH/out" "$SCRATCH/tiger-1.json"
expect_exit 0 plan --problem tiger --planner adaptive --depth 3 --obs-samples 10 --particles 30 --threads 4 --json
cp "$SCRATCH/out" "$SCRATCH/tiger-4.json"
compare "$SCRATCH/tiger-1.json" "$SCRATCH/tiger-4.json" || fail "plan --problem tiger: the thread counts disagree"

# `sextant run --threads N`: the closed loop plans on N workers and flies the
# same mission (actions, rewards, belief means) for every N; the beacon
# mission in its simulator and a model-world problem.
compare_runs() {
  python3 - "$@" <<'PY'
import json, sys
runs = [json.load(open(p)) for p in sys.argv[1:]]
def strip(j):
    j = dict(j)
    for key in ("planning_time_s", "threads", "firmware"):
        j.pop(key, None)
    return j
first = strip(runs[0])
for path, run in zip(sys.argv[1:], runs):
    assert strip(run) == first, path
print([r["threads"] for r in runs])
PY
}
for n in 1 3; do
  expect_exit 0 run --steps 4 --seed 5 --depth 2 --obs-samples 6 --particles 20 --threads "$n" --json
  expect_contains "$SCRATCH/out" "\"threads\":$n"
  cp "$SCRATCH/out" "$SCRATCH/run-$n.json"
  expect_exit 0 run --problem tiger --steps 5 --seed 5 --depth 3 --obs-samples 6 --particles 20 --threads "$n" --json
  expect_contains "$SCRATCH/out" "\"threads\":$n"
  cp "$SCRATCH/out" "$SCRATCH/run-tiger-$n.json"
done
compare_runs "$SCRATCH/run-1.json" "$SCRATCH/run-3.json" || fail "run: the thread counts disagree"
compare_runs "$SCRATCH/run-tiger-1.json" "$SCRATCH/run-tiger-3.json" || fail "run --problem tiger: the thread counts disagree"

# The focused planner: its expansions on N workers; the same bounds, trial
# and node counts, on beacon (with and without leaf expectation) and Tiger,
# and the same mission.
for n in 1 3; do
  expect_exit 0 plan --planner focused --depth 3 --obs-samples 8 --particles 10 --threads "$n" --json
  expect_contains "$SCRATCH/out" "\"threads\":$n"
  cp "$SCRATCH/out" "$SCRATCH/focused-$n.json"
  expect_exit 0 plan --planner focused --depth 3 --obs-samples 8 --particles 10 --leaf-expectation --seed 4 \
    --threads "$n" --json
  cp "$SCRATCH/out" "$SCRATCH/focused-le-$n.json"
  expect_exit 0 plan --problem tiger --planner focused --depth 3 --obs-samples 10 --particles 30 --threads "$n" --json
  cp "$SCRATCH/out" "$SCRATCH/focused-tiger-$n.json"
  expect_exit 0 run --planner focused --steps 4 --seed 5 --depth 2 --obs-samples 6 --particles 20 --threads "$n" --json
  expect_contains "$SCRATCH/out" "\"threads\":$n"
  cp "$SCRATCH/out" "$SCRATCH/run-focused-$n.json"
done
for f in focused focused-le focused-tiger; do
  compare "$SCRATCH/$f-1.json" "$SCRATCH/$f-3.json" || fail "plan --planner focused ($f): the thread counts disagree"
done
python3 - "$SCRATCH/focused-1.json" <<'PY' || fail "plan --planner focused: the session expanded nothing"
import json, sys
assert json.load(open(sys.argv[1]))["nodes_expanded"] > 1
PY
compare_runs "$SCRATCH/run-focused-1.json" "$SCRATCH/run-focused-3.json" ||
  fail "run --planner focused: the thread counts disagree"

expect_exit 0 plan --planner adaptive --depth 2 --obs-samples 5 --particles 5 --json
expect_contains "$SCRATCH/out" "\"threads\":"
for bad in 0 65 two; do
  expect_exit 2 plan --planner adaptive --threads "$bad"
  expect_contains "$SCRATCH/err" "--threads"
done
