# `sextant bench exact --threads`: every thread count gives the first count's
# results on every seed, the JSON names the counts, and a bad count is a usage
# error.
source "$(dirname "$0")/lib.sh"


expect_exit 0 bench exact --depths 2,3 --seeds 3 --min-time-ms 0 --threads 1,2,3 --json
[[ "$(json_get 'd["threads"]')" == "[1, 2, 3]" ]] || fail "threads: $(json_get 'd["threads"]')"
# Two depths, four planners (full and three configurations), three counts.
[[ "$(json_get 'len(d["thread_rows"])')" == 24 ]] || fail "thread_rows: $(json_get 'len(d["thread_rows"])')"
json_get 'all(r["same_result"] == r["seeds"] == 3 for r in d["thread_rows"])' | grep -q True ||
  fail "some thread count gave another result"
json_get 'all((r["serial_fraction"] is None) == (r["planner"] == "full") for r in d["thread_rows"])' | grep -q True ||
  fail "serial_fraction: the adaptive configurations only"
json_get 'all(0 <= r["serial_fraction"] <= 1 for r in d["thread_rows"] if r["planner"] != "full")' | grep -q True ||
  fail "serial_fraction out of [0, 1]"
[[ "$(json_get 'len(d["rows"])')" == 6 ]] || fail "rows"

# One count: the table of docs/benchmarks.md, no thread table.
expect_exit 0 bench exact --depths 2 --seeds 2 --min-time-ms 0
expect_contains "$SCRATCH/out" "one thread"
if grep -q "wall-clock time per thread count" "$SCRATCH/out"; then fail "a thread table for one count"; fi

expect_exit 2 bench exact --threads 0
expect_exit 2 bench exact --threads 1,65
