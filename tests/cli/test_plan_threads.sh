# `sextant plan --threads N`: every thread count plans the same session (the
# JSON is the same but for the times and `threads`, which says how many
# planned), on both planners and on a model other than beacon; planning with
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

expect_exit 0 plan --planner adaptive --depth 2 --obs-samples 5 --particles 5 --json
expect_contains "$SCRATCH/out" "\"threads\":"
for bad in 0 65 two; do
  expect_exit 2 plan --planner adaptive --threads "$bad"
  expect_contains "$SCRATCH/err" "--threads"
done
