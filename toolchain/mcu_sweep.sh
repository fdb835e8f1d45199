#!/usr/bin/env bash
# The MCU configuration sweep of docs/benchmarks.md: for each planner setting
# d,C,N it builds an M7 image with the mcu-sweep profile (the mcu profile's
# capacities and filter, apps/beacon/include/sextant/beacon/firmware_profiles.hpp)
# into build/m7-sweep-dDcCnN, flies the default mission on seeds 1-30 under
# qemu -icount (sextant bench soak, faults off), and compares each seed with
# the host default (`sextant run --seed S`, the same seeds): instructions per
# planning session, goal without collision, mean reward and the mean paired
# difference with its standard error (the standard deviation of the 30
# per-seed differences over sqrt(30)). The host runs are kept in OUT/host.jsonl and reused.
#   toolchain/mcu_sweep.sh SEXTANT OUT d,C,N [d,C,N ...]
# e.g. toolchain/mcu_sweep.sh build/host-release/sextant out/sweep 2,8,16 3,8,16
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 SEXTANT OUT d,C,N [d,C,N ...]" >&2
  exit 2
fi
sextant=$(realpath "$1")
mkdir -p "$2"
out=$(realpath "$2")
shift 2
cd "$(dirname "$0")/.."  # the presets and build/ are the repository's
seeds=30
if [ ! -s "$out/host.jsonl" ]; then
  for s in $(seq 1 $seeds); do "$sextant" run --seed "$s" --json 2>/dev/null; done >"$out/host.jsonl.part"
  mv "$out/host.jsonl.part" "$out/host.jsonl"
fi
results=()
for cfg in "$@"; do
  IFS=, read -r d c n <<<"$cfg"
  name=d${d}c${c}n${n}
  dir=build/m7-sweep-$name
  cmake --preset cortex-m7 -B "$dir" -DSEXTANT_FIRMWARE_PROFILE=mcu-sweep -DSEXTANT_MCU_SWEEP_DEPTH="$d" \
    -DSEXTANT_MCU_SWEEP_OBS_SAMPLES="$c" -DSEXTANT_MCU_SWEEP_PARTICLES="$n" >"$out/$name.configure.log"
  cmake --build "$dir" -j1 --target sextant_firmware_mps2_an500 >"$out/$name.build.log"
  "$sextant" bench soak --target mps2-an500 --firmware "$dir/sextant_firmware_mps2_an500.elf" --missions $seeds \
    --dropout 0 --outliers 0 --stuck 0 --delay 0 --nan 0 --progress-every 0 --json >"$out/$name.json"
  results+=("$out/$name.json")
done
python3 - "$out/host.jsonl" "${results[@]}" <<'PY'
import json, re, sys
host = [json.loads(line) for line in open(sys.argv[1])]
host_goal = sum(1 for h in host if h["reached_goal"] and h["collisions"] == 0)
host_mean = sum(h["total_reward"] for h in host) / len(host)
print(f"host default (sextant run): goal without collision {host_goal}/{len(host)}, mean reward {host_mean:.1f}")
print("| d | C | N | instructions per session: median | max | within 60 M | goal without collision (host) "
      "| mean reward (host) | mean paired difference (standard error) | stack used |")
print("|---|---|---|---|---|---|---|---|---|---|")
for path in sys.argv[2:]:
    m7 = json.load(open(path))
    d, c, n = re.search(r"d(\d+)c(\d+)n(\d+)\.json$", path).groups()
    fw, ins = m7["firmware"], m7["instructions_per_plan"]
    assert (fw["depth"], fw["obs_samples"]) == (int(d), int(c)), (path, fw)
    per = m7["per_mission"]
    assert [p["seed"] for p in per] == list(range(1, len(host) + 1)), path
    diff = [p["total_reward"] - h["total_reward"] for p, h in zip(per, host)]
    mean = sum(p["total_reward"] for p in per) / len(per)
    d_mean = sum(diff) / len(diff)
    se = (sum((x - d_mean) ** 2 for x in diff) / (len(diff) - 1) / len(diff)) ** 0.5
    print(f"| {d} | {c} | {n} | {ins['median']:,.0f} "
          f"| {ins['max']:,.0f} | {'yes' if ins['max_within_budget'] else 'no'} "
          f"| {m7['goal_without_collision']}/{len(per)} ({host_goal}) | {mean:.1f} ({host_mean:.1f}) "
          f"| {d_mean:+.1f} = {100 * d_mean / host_mean:+.1f}% ({se:.1f}) "
          f"| {m7['image_stack_used_bytes']['after_last_mission']:,} B |")
PY
