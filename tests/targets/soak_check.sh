#!/usr/bin/env bash
# The short soak on the Cortex-M7: ten faulted missions in a row on one M7
# image under qemu (a new upload and hello per mission), against the same ten
# missions on the host's in-process firmware with the same profile. Passes
# when they agree mission for mission (goals, collisions, holds, rewards) and
# the image's stack report stays inside its reserve. Exits 77 (skipped) when
# the host's sextant is not built.
#   soak_check.sh SEXTANT IMAGE
sextant=$1
image=$2
source "$(dirname "$0")/lib.sh"
skip_unless_built "$sextant" "host sextant" host-debug
"$sextant" bench soak --target mps2-an500 --firmware "$image" --missions 10 --progress-every 0 --json >"$scratch/m7.json"
"$sextant" bench soak --target host --missions 10 --tick-clock --progress-every 0 --json >"$scratch/host.json"
python3 - "$scratch/m7.json" "$scratch/host.json" <<'PY'
import json, sys
m7, host = (json.load(open(p)) for p in sys.argv[1:3])
assert m7["faults_injected"] == host["faults_injected"], (m7["faults_injected"], host["faults_injected"])
for a, b in zip(m7["per_mission"], host["per_mission"], strict=True):
    for key in ("seed", "goal_without_collision", "collisions", "holds"):
        assert a[key] == b[key], (key, a, b)
    assert abs(a["total_reward"] - b["total_reward"]) < 1e-9, (a, b)
stack = m7["image_stack_used_bytes"]
assert 0 < stack["after_last_mission"] < stack["reserve"], stack
print(f"ok: 10 faulted missions on the M7 image equal the host's; goal {m7['goal_without_collision']}/10, "
      f"stack used {stack['after_last_mission']} of {stack['reserve']} bytes")
PY
