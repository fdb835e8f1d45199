# `sextant bench sparse --shard i/n` and `sextant bench merge`: the shards of a
# run, merged, give the unsharded run's rows: the same sessions in the same
# order with the same actions, certificates, outcomes, regret bounds, goal
# counts and collisions (timings differ from process to process, so only the
# non-time keys are compared; the time summaries are checked to be the
# medians of the merged sessions' times). The same for the focused planner's
# rows, Experiment 3's first sessions and mission and Experiment 2's, run
# apart (--only-focused) to keep the Debug build's time down. Also the bad
# inputs: a shard given twice, a missing shard, a file that is not a shard, a
# bad --shard value.
source "$(dirname "$0")/lib.sh"

# Runs bench sparse with the given options unsharded and as shards 1/2 and
# 2/2, merges the shards, and leaves all.json, shard1.json and merged.json in
# $SCRATCH.
run_and_merge() {
  expect_exit 0 "$@"
  cp "$SCRATCH/out" "$SCRATCH/all.json"
  for i in 1 2; do
    expect_exit 0 "$@" --shard "$i/2"
    cp "$SCRATCH/out" "$SCRATCH/shard$i.json"
  done
  expect_exit 0 bench merge "$SCRATCH/shard2.json" "$SCRATCH/shard1.json" --json
  cp "$SCRATCH/out" "$SCRATCH/merged.json"
  expect_contains "$SCRATCH/err" "missions: "
}

# The merged rows equal the unsharded rows but for the times ($1: the rows'
# time keys, $2: the records'); the merged time summaries are the medians of
# the merged records' times.
compare_merged() {
  python3 - "$SCRATCH/all.json" "$SCRATCH/merged.json" "$1" "$2" <<'PY'
import json, statistics, sys
whole, merged = (json.load(open(p)) for p in sys.argv[1:3])
TIMES, RECORD_TIMES = set(sys.argv[3].split()), set(sys.argv[4].split())
assert merged["merged_shards"] == 2
assert len(whole["rows"]) == len(merged["rows"]) > 0
for a, b in zip(whole["rows"], merged["rows"]):
    for key in set(a) | set(b):
        if key in TIMES:
            continue
        if key in ("session_records", "mission_records"):
            strip = lambda rs: [{k: v for k, v in r.items() if k not in RECORD_TIMES} for r in rs]
            assert strip(a[key]) == strip(b[key]), (a["name"], key)
        else:
            assert a.get(key) == b.get(key), (a["name"], key, a.get(key), b.get(key))
    time_key = "focused_s" if b.get("kind") == "focused" else "adaptive_s"
    times = [r[time_key] for r in b["session_records"]]
    if times:
        summary = b["median_focused_s"] if time_key == "focused_s" else b["median_adaptive_s"]
        assert abs(summary - statistics.median(times)) < 1e-12, b["name"]
print("merged == unsharded on", len(whole["rows"]), "rows")
PY
}

# --- the focused planner's rows --------------------------------------------
run_and_merge bench sparse --only-focused --seeds 2 --focused-full-seeds 0 --mission-seeds 1 \
  --focused-full-mission-seeds 0 --exp2-seeds 2 --exp2-sizes 6 --json
compare_merged "median_focused_s p90_focused_s median_full_s ratio_full_over_focused median_mission_focused_s" \
  "focused_s full_s" || fail "merged focused rows differ from the unsharded run's"
python3 - "$SCRATCH/shard1.json" "$SCRATCH/merged.json" <<'PY' || fail "the focused rows of a shard are wrong"
import json, sys
shard1, merged = (json.load(open(p)) for p in sys.argv[1:3])
names = [r["name"] for r in merged["rows"]]
assert all(r["kind"] == "focused" for r in merged["rows"]), names
# Shard 1 of 2: first-session seed 1 of 1..2, the one mission, problem 1 of Experiment 2's 1..2.
assert [r["sessions"] for r in shard1["rows"] if "first session" in r["name"]] == [1, 1]
assert [r["missions"] for r in shard1["rows"] if "mission" in r["name"]] == [1, 1]
assert [r["sessions"] for r in shard1["rows"] if r["name"].startswith("exp2")] == [1]
assert all(rec["seed"] == 1 for r in shard1["rows"] for rec in r["session_records"]), names
assert all(r["certified_broken"] == 0 for r in merged["rows"]), names
PY

# --- the full and adaptive planners' rows -------------------------------------
run_and_merge bench sparse --seeds 2 --plain-full-seeds 0 --mission-seeds 1 --exp2-seeds 0 --skip-focused --json
compare_merged "median_full_s median_adaptive_s p90_adaptive_s adaptive_under_50ms ratio median_mission_full_s
median_mission_adaptive_s" "full_s adaptive_s" || fail "merged rows differ from the unsharded run's"
python3 - "$SCRATCH/all.json" "$SCRATCH/shard1.json" <<'PY' || fail "the rows of a shard are wrong"
import json, sys
whole, shard1 = (json.load(open(p)) for p in sys.argv[1:3])
assert "shard" not in whole and shard1["shard"] == {"index": 1, "count": 2}
# One of the two first sessions in shard 1, and the one mission.
assert shard1["rows"][2]["sessions"] == 1, shard1["rows"][2]["sessions"]
assert shard1["rows"][-1]["missions"] == 1
PY

expect_exit 3 bench merge "$SCRATCH/shard1.json" "$SCRATCH/shard1.json"
expect_contains "$SCRATCH/err" "is given twice"
expect_exit 3 bench merge "$SCRATCH/shard1.json"
expect_contains "$SCRATCH/err" "shard 2/2 is missing"
expect_exit 3 bench merge "$SCRATCH/all.json" "$SCRATCH/shard1.json"
expect_contains "$SCRATCH/err" "all.json: shard: missing"
echo '{"bench": "sparse", "shard": {"index": 2, "count": 2}, "rows": []}' >"$SCRATCH/empty.json"
expect_exit 3 bench merge "$SCRATCH/shard1.json" "$SCRATCH/empty.json"
expect_contains "$SCRATCH/err" "empty.json: "
expect_exit 2 bench sparse --shard 2/1
expect_contains "$SCRATCH/err" "--shard: expected i/n"
expect_exit 2 bench sparse --shard x/2
expect_exit 2 bench merge
