#!/usr/bin/env bash
# The MCU configuration sweep of docs/benchmarks.md: for each setting it builds
# an M7 image with the mcu-sweep profile (the mcu profile's capacities,
# apps/beacon/include/sextant/beacon/firmware_profiles.hpp) in build/m7-sweep
# (one build tree, reconfigured per setting, so only the application's files
# recompile; each image is kept as OUT/NAME.elf), flies the default mission on
# seeds 1-30 under qemu -icount (sextant bench soak, faults off), and compares
# each seed with the host default (`sextant run --seed S`, the same seeds):
# instructions per planning session, goal without collision, mean reward and
# the mean paired difference with its standard error (the standard deviation
# of the 30 per-seed differences over sqrt(30)). The host runs are kept in
# OUT/host.jsonl and reused.
#   toolchain/mcu_sweep.sh SEXTANT OUT d,C,N[,F[,I[,L]]] ...
# d, C, N: the planner's depth, observation samples and tree particles; F: the
# filter's particles (default 32), I: the iteration budget (default 50), L: 1
# for the leaf expectation (default 0). NAME is dDcCnNfFiIlL.
# e.g. toolchain/mcu_sweep.sh build/host-release/sextant out/sweep 3,10,20 3,10,20,50
# FIRST_SEED=31 flies seeds 31-60 instead (a check on other seeds; give it its own OUT).
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 SEXTANT OUT d,C,N[,F[,I[,L]]] ..." >&2
  exit 2
fi
sextant=$(realpath "$1")
mkdir -p "$2"
out=$(realpath "$2")
shift 2
cd "$(dirname "$0")/.."  # the presets and build/ are the repository's
seeds=30
first=${FIRST_SEED:-1}
case $first in '' | *[!0-9]* | 0) echo "$0: FIRST_SEED: expected a whole number >= 1, got '$first'" >&2; exit 2 ;; esac
if [ ! -s "$out/host.jsonl" ]; then
  for s in $(seq "$first" $((first + seeds - 1))); do "$sextant" run --seed "$s" --json 2>/dev/null; done >"$out/host.jsonl.part"
  mv "$out/host.jsonl.part" "$out/host.jsonl"
fi
results=()
for cfg in "$@"; do
  IFS=, read -r d c n f i l <<<"$cfg"
  f=${f:-32} i=${i:-50} l=${l:-0}
  for v in "$d" "$c" "$n" "$f" "$i" "$l"; do
    case $v in '' | *[!0-9]*) echo "$0: '$cfg': expected d,C,N[,F[,I[,L]]], whole numbers" >&2; exit 2 ;; esac
  done
  name=d${d}c${c}n${n}f${f}i${i}l${l}
  dir=build/m7-sweep
  cmake --preset cortex-m7 -B "$dir" -DSEXTANT_FIRMWARE_PROFILE=mcu-sweep -DSEXTANT_MCU_SWEEP_DEPTH="$d" \
    -DSEXTANT_MCU_SWEEP_OBS_SAMPLES="$c" -DSEXTANT_MCU_SWEEP_PARTICLES="$n" -DSEXTANT_MCU_SWEEP_FILTER_PARTICLES="$f" \
    -DSEXTANT_MCU_SWEEP_ITERATIONS="$i" -DSEXTANT_MCU_SWEEP_LEAF_EXPECTATION="$l" >"$out/$name.configure.log"
  nice -n 10 cmake --build "$dir" -j1 --target sextant_firmware_mps2_an500 >"$out/$name.build.log"
  cp "$dir/sextant_firmware_mps2_an500.elf" "$out/$name.elf"
  "$sextant" bench soak --target mps2-an500 --firmware "$out/$name.elf" --seed "$first" --missions $seeds \
    --dropout 0 --outliers 0 --stuck 0 --delay 0 --nan 0 --progress-every 0 --json >"$out/$name.json"
  results+=("$out/$name.json")
done
python3 - "$first" "$out/host.jsonl" "${results[@]}" <<'PY'
import json, re, sys
first = int(sys.argv[1])
host = [json.loads(line) for line in open(sys.argv[2])]
host_goal = sum(1 for h in host if h["reached_goal"] and h["collisions"] == 0)
host_mean = sum(h["total_reward"] for h in host) / len(host)
print(f"seeds {first}-{first + len(host) - 1}; host default (sextant run): goal without collision {host_goal}/{len(host)}, mean reward {host_mean:.1f}")
print("| d | C | N | filter | iterations | leaf expectation | instructions per session: median | max | within 60 M "
      "| goal without collision (host) | mean reward (host) | mean paired difference (standard error) | stack used |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for path in sys.argv[3:]:
    m7 = json.load(open(path))
    d, c, n, f, i, l = re.search(r"d(\d+)c(\d+)n(\d+)f(\d+)i(\d+)l(\d+)\.json$", path).groups()
    fw, ins = m7["firmware"], m7["instructions_per_plan"]
    assert (fw["depth"], fw["obs_samples"], fw["particles"]) == (int(d), int(c), int(f)), (path, fw)
    per = m7["per_mission"]
    assert [p["seed"] for p in per] == list(range(first, first + len(host))), path
    diff = [p["total_reward"] - h["total_reward"] for p, h in zip(per, host)]
    mean = sum(p["total_reward"] for p in per) / len(per)
    d_mean = sum(diff) / len(diff)
    se = (sum((x - d_mean) ** 2 for x in diff) / (len(diff) - 1) / len(diff)) ** 0.5
    print(f"| {d} | {c} | {n} | {f} | {i} | {'yes' if l == '1' else 'no'} | {ins['median']:,.0f} "
          f"| {ins['max']:,.0f} | {'yes' if ins['max_within_budget'] else 'no'} "
          f"| {m7['goal_without_collision']}/{len(per)} ({host_goal}) | {mean:.1f} ({host_mean:.1f}) "
          f"| {d_mean:+.1f} = {100 * d_mean / host_mean:+.1f}% ({se:.1f}) "
          f"| {m7['image_stack_used_bytes']['after_last_mission']:,} B |")
PY
