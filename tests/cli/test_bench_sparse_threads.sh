# `sextant bench sparse --threads N`: the focused planner's first sessions are
# also planned on N worker threads and compared with the serial sessions; the
# rows report the thread count, both wall-clock medians, the speed-up and how
# many sessions were identical (all of them). Without the option the rows say
# 1 thread and carry no thread timings; a count outside [1, 64] is a usage
# error (2) naming --threads.
source "$(dirname "$0")/lib.sh"

args=(bench sparse --only-focused --seeds 1 --focused-full-seeds 0 --mission-seeds 0 --json)
expect_exit 0 "${args[@]}" --threads 2
cp "$SCRATCH/out" "$SCRATCH/two.json"
expect_contains "$SCRATCH/err" "2 threads (wall clock)"
expect_exit 0 "${args[@]}"
cp "$SCRATCH/out" "$SCRATCH/one.json"

python3 - "$SCRATCH/two.json" "$SCRATCH/one.json" <<'PY' || fail "bench sparse --threads: the rows are wrong"
import json, sys
two, one = (json.load(open(p)) for p in sys.argv[1:3])
assert two["threads"] == 2 and one["threads"] == 1
first = [r for r in two["rows"] if r["name"].startswith("exp3 first session: focused")]
assert len(first) == 2, [r["name"] for r in two["rows"]]
for r in first:
    assert r["threads"] == 2, r
    assert r["identical_to_serial"] == r["sessions"] == 1, r
    assert r["median_focused_serial_wall_s"] > 0 and r["median_focused_threads_wall_s"] > 0, r
    assert 0 < r["median_serial_fraction"] < 1, r
    assert abs(r["speedup_threads"] - r["median_focused_serial_wall_s"] / r["median_focused_threads_wall_s"]) < 1e-12
for r in one["rows"]:
    assert r["threads"] == 1 and "speedup_threads" not in r, r
# The serial rows' results do not depend on the option.
keys = ("certified", "outcomes", "median_nodes_expanded", "median_regret_bound", "sessions")
assert [[r[k] for k in keys] for r in two["rows"]] == [[r[k] for k in keys] for r in one["rows"]]
PY

for bad in 0 65 two; do
  expect_exit 2 bench sparse --only-focused --threads "$bad"
  expect_contains "$SCRATCH/err" "--threads"
done
