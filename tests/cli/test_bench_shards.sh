# `sextant bench sparse --shard i/n` and `sextant bench merge`: the shards of a
# run, merged, give the unsharded run's rows: the same sessions in the same
# order with the same actions, certificates, outcomes, regret bounds, goal
# counts and collisions (timings differ from process to process, so only the
# non-time keys are compared; the time summaries are checked to be the
# medians of the merged sessions' times). Also the bad inputs: a shard given
# twice, a missing shard, a file that is not a shard, a bad --shard value.
source "$(dirname "$0")/lib.sh"

args=(bench sparse --seeds 2 --plain-full-seeds 0 --mission-seeds 1 --exp2-seeds 0 --skip-focused --json)
expect_exit 0 "${args[@]}"
cp "$SCRATCH/out" "$SCRATCH/all.json"
for i in 1 2; do
  expect_exit 0 "${args[@]}" --shard "$i/2"
  cp "$SCRATCH/out" "$SCRATCH/shard$i.json"
done
expect_exit 0 bench merge "$SCRATCH/shard2.json" "$SCRATCH/shard1.json" --json
cp "$SCRATCH/out" "$SCRATCH/merged.json"
expect_contains "$SCRATCH/err" "missions: "

python3 - "$SCRATCH/all.json" "$SCRATCH/merged.json" "$SCRATCH/shard1.json" <<'PY' || fail "merged rows differ from the unsharded run's"
import json, statistics, sys
whole, merged, shard1 = (json.load(open(p)) for p in sys.argv[1:4])
assert merged["merged_shards"] == 2
assert "shard" not in whole and shard1["shard"] == {"index": 1, "count": 2}
# One of the two first sessions in shard 1, and the one mission.
assert shard1["rows"][2]["sessions"] == 1, shard1["rows"][2]["sessions"]
assert shard1["rows"][-1]["missions"] == 1 and merged["rows"][-1]["missions"] == 1
TIMES = {"median_full_s", "median_adaptive_s", "p90_adaptive_s", "adaptive_under_50ms", "ratio",
         "median_mission_full_s", "median_mission_adaptive_s"}
RECORD_TIMES = {"full_s", "adaptive_s"}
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
    times = [r["adaptive_s"] for r in b["session_records"]]
    if times:
        assert abs(b["median_adaptive_s"] - statistics.median(times)) < 1e-12, b["name"]
print("merged == unsharded on", len(whole["rows"]), "rows")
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
