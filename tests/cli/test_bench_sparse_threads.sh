# `sextant bench sparse --threads N`: the focused planner's first sessions are
# also planned on N worker threads and compared with the serial sessions; the
# rows report the thread count, both wall-clock medians, the speed-up and how
# many sessions were identical (all of them). Without the option the rows say
# 1 thread and carry no thread timings; a count outside [1, 64] is a usage
# error (2) naming --threads.
#
# Also the focused planner's Experiment 2 rows, on one small problem
# (--exp2-sizes 10: K = N = 50 and 90 take minutes in a Debug build):
# --only-focused gives Experiment 3's focused rows and one Experiment 2 row
# per K, no adaptive row, with a consistent summary; a certified session
# never disagrees with the full planner; --skip-focused and --skip-exp2 leave
# the row out; a K outside [1, 100] is a usage error (2) naming --exp2-sizes.
# (A run of every row, which would also show the adaptive rows sharing the
# full session, takes 20 s in a Debug build: not here.)
source "$(dirname "$0")/lib.sh"

args=(bench sparse --only-focused --seeds 1 --focused-full-seeds 0 --mission-seeds 0 --skip-exp2 --json)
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
assert not [r for r in one["rows"] + two["rows"] if r["name"].startswith("exp2")], "--skip-exp2 ran Experiment 2"
# The serial rows' results do not depend on the option.
keys = ("certified", "outcomes", "median_nodes_expanded", "median_regret_bound", "sessions")
assert [[r[k] for k in keys] for r in two["rows"]] == [[r[k] for k in keys] for r in one["rows"]]
PY

for bad in 0 65 two; do
  expect_exit 2 bench sparse --only-focused --threads "$bad"
  expect_contains "$SCRATCH/err" "--threads"
done

# --- Experiment 2's focused rows ---------------------------------------------
small=(--seeds 1 --focused-full-seeds 0 --mission-seeds 0 --exp2-seeds 1 --exp2-sizes 10 --json)
expect_exit 0 bench sparse --only-focused "${small[@]}"
cp "$SCRATCH/out" "$SCRATCH/only.json"
expect_contains "$SCRATCH/err" "exp2 K=N=10: focused vs full"
expect_exit 0 bench sparse --only-focused --skip-focused "${small[@]}"
cp "$SCRATCH/out" "$SCRATCH/none.json"

python3 - "$SCRATCH/only.json" "$SCRATCH/none.json" <<'PY' || fail "bench sparse: Experiment 2's focused rows are wrong"
import json, sys
only, none = (json.load(open(p)) for p in sys.argv[1:3])
FOCUSED = "exp2 K=N=10: focused vs full"
names = [r["name"] for r in only["rows"]]
assert names == ["exp3 first session: focused vs plain full", "exp3 first session: focused+le vs improved full",
                 FOCUSED], names
row = only["rows"][-1]
assert row["sessions"] == row["checked_against_full"] == 1, row
assert sum(row["outcomes"].values()) == 1, row
assert set(row["outcomes"]) <= {"separated", "tie", "pool_exhausted", "deadline"}, row
ends = row["outcomes"]
assert row["certified"] == row["certified_checked"] == ends.get("separated", 0) + ends.get("tie", 0), row
# The guarantee: a certified action is the full planner's.
assert row["certified_broken"] == 0 and row["certified_same_action"] == row["certified_checked"], row
assert row["median_focused_s"] > 0 and row["median_full_s"] > 0, row
assert abs(row["ratio_full_over_focused"] - row["median_full_s"] / row["median_focused_s"]) < 1e-12, row
# d = 3, |A| = 2, K = 10: at most 1 + 20 + 400 posteriors and 2 + 40 + 800 propagated nodes.
assert 1 <= row["median_opened_posteriors"] <= 421 and 1 <= row["median_nodes_expanded"] <= 842, row

assert none["rows"] == [], none["rows"]
PY

for bad in 0 101 x; do
  expect_exit 2 bench sparse --exp2-sizes "$bad"
  expect_contains "$SCRATCH/err" "--exp2-sizes"
done
