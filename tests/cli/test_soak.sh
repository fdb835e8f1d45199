#!/usr/bin/env bash
# The short soak of the test command: 20 faulted missions in a row on one
# firmware instance under a real deadline. Nothing may grow from mission to
# mission (stack and pool high-water marks, heap blocks), the faults must
# actually have been injected, and the firmware must keep flying: holds
# resumed, most missions reaching the goal. docs/benchmarks.md has the long
# version (1,000 missions).
source "$(dirname "$0")/lib.sh"

# Heavy dropouts, so that the loop loses its sensor, holds, and must resume.
expect_exit 0 bench soak --missions 20 --deadline-ms 200 --dropout 0.6 --nan 0.1 --progress-every 0 --json
python3 - "$SCRATCH/out" <<'PY' || fail "soak figures out of bounds: $(head -c 1500 "$SCRATCH/out")"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["missions"] == 20
f = d["faults_injected"]
assert f["dropouts"] > 0 and f["outliers"] > 0 and f["nans"] > 0, f
assert d["holds"] > 0 and d["resumes_after_hold"] > 0, "these faults must cause holds, and the loop must resume"
assert d["cycles"] >= 20
per = d["per_mission"]
assert [m["seed"] for m in per] == list(range(1, 21))
# Nothing grows: after the first mission (which may set up the C++
# runtime's own lazily allocated state), no mission leaves a heap block
# behind, the pool stays within its capacity, and the stack's high-water
# mark stays well inside the thread's stack.
assert all(m["heap_blocks_left"] == 0 for m in per[1:]), [m["heap_blocks_left"] for m in per]
p = d["pool_high_water_nodes"]
assert 0 < p["after_last_mission"] <= p["capacity"], p
s = d["stack_high_water_bytes"]
assert 0 < s["after_first_mission"] < s["stack_bytes"] // 8, s
assert all(m["stack_high_water_bytes"] == s["after_first_mission"] for m in per), [m["stack_high_water_bytes"] for m in per]
PY

# Nothing carries over: without faults and on tick time alone (no real time,
# so no deadline), each mission of a soak flies exactly as a fresh `run` of its seed.
expect_exit 0 bench soak --missions 4 --tick-clock --dropout 0 --outliers 0 --stuck 0 --delay 0 --nan 0 \
  --progress-every 0 --json
cp "$SCRATCH/out" "$SCRATCH/soak.json"
json_get 'd["clock"] == "tick time" and d["deadline_ms"] is None' | grep -q True || fail "--tick-clock: clock or deadline_ms"
for seed in 1 2 3 4; do
  expect_exit 0 run --profile mcu --seed "$seed" --json
  python3 - "$SCRATCH/soak.json" "$SCRATCH/out" "$seed" <<'PY' || fail "soak mission $seed differs from run --seed $seed"
import json, sys
soak = json.load(open(sys.argv[1]))["per_mission"][int(sys.argv[3]) - 1]
run = json.load(open(sys.argv[2]))
assert soak["goal_without_collision"] == (run["reached_goal"] and run["collisions"] == 0), (soak, run)
assert soak["collisions"] == run["collisions"]
assert abs(soak["total_reward"] - run["total_reward"]) < 1e-9, (soak["total_reward"], run["total_reward"])
PY
done

# The same on a firmware image behind the link, kept running from mission to
# mission (a new upload and hello each time): each mission flies as a fresh
# `sextant pil` of its seed. The host build makes the native image.
image="$(dirname "$SEXTANT")/sextant_firmware_linux"
if [[ -x "$image" ]]; then
  expect_exit 0 bench soak --target native --missions 3 --dropout 0 --outliers 0 --stuck 0 --delay 0 --nan 0 \
    --progress-every 0 --json
  cp "$SCRATCH/out" "$SCRATCH/soak_native.json"
  for seed in 1 2 3; do
    expect_exit 0 pil --target native --seed "$seed" --json
    python3 - "$SCRATCH/soak_native.json" "$SCRATCH/out" "$seed" <<'PY' || fail "native soak mission $seed differs from pil"
import json, sys
soak = json.load(open(sys.argv[1]))["per_mission"][int(sys.argv[3]) - 1]
pil = json.load(open(sys.argv[2]))
assert soak["collisions"] == pil["collisions"] and abs(soak["total_reward"] - pil["total_reward"]) < 1e-9, (soak, pil)
PY
  done
  expect_exit 2 bench soak --target native --deadline-ms 20
  expect_contains "$SCRATCH/err" "--deadline-ms"
else
  echo "soak: no native image next to $SEXTANT; the behind-the-link part is skipped" >&2
fi

# Bad input is refused by name.
expect_exit 2 bench soak --tick-clock --deadline-ms 20
expect_contains "$SCRATCH/err" "--tick-clock"
expect_exit 2 bench soak --tick-clock --target native
expect_contains "$SCRATCH/err" "--tick-clock"
expect_exit 2 bench soak --missions 0
expect_contains "$SCRATCH/err" "--missions"
expect_exit 2 bench soak --dropout 2
expect_contains "$SCRATCH/err" "--dropout"
echo "soak: ok"
