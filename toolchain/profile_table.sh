#!/usr/bin/env bash
# The size and time table per firmware profile of docs/targets.md: for each
# Cortex-M7 image of a cortex-m7 build tree (beacon, tiger, lightdark,
# lightdark2d, precise_beacon, rocksample, laser_tag, each with the profile the tree was
# configured with), its flash (text + data) and
# RAM (data + bss + the stack reserve, arm-none-eabi-size), the stack it used
# (the image's own report), the instructions of its planning sessions under
# qemu -icount and the rewards, on seeds 1-30 with no sensor faults. Beacon
# flies the default mission on one running image (sextant bench soak); tiger
# and lightdark fly one `sextant pil --problem P` per seed (10 steps), whose
# JSON gives the median and maximum of each mission's sessions, and
# lightdark2d flies `--problem lightdark2d-policies` up to 50 steps and
# precise_beacon `--problem precise-beacon` up to 40, which end at the goal
# or a collision, rocksample `--problem rocksample-tours` up to 100,
# which end at the exit, and laser_tag `--problem laser-tag` up to 100,
# which end at the tag.
#   toolchain/profile_table.sh SEXTANT M7_BUILD_DIR
# e.g. toolchain/profile_table.sh build/host-release/sextant build/cortex-m7
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 SEXTANT M7_BUILD_DIR" >&2
  exit 2
fi
sextant=$(realpath "$1")
build=$(realpath "$2")
[ -x "$sextant" ] || { echo "$0: $1: not an executable sextant" >&2; exit 2; }
reserve=$(sed -n 's/^SEXTANT_MCU_STACK_RESERVE:STRING=//p' "$build/CMakeCache.txt")
[ -n "$reserve" ] || { echo "$0: $build: not a cortex-m7 build tree (no SEXTANT_MCU_STACK_RESERVE)" >&2; exit 2; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
seeds=30
images=(beacon:sextant_firmware_mps2_an500.elf tiger:sextant_firmware_mps2_an500_tiger.elf
  lightdark:sextant_firmware_mps2_an500_lightdark.elf lightdark2d-policies:sextant_firmware_mps2_an500_lightdark2d.elf
  precise-beacon:sextant_firmware_mps2_an500_precise_beacon.elf
  rocksample-tours:sextant_firmware_mps2_an500_rocksample.elf laser-tag:sextant_firmware_mps2_an500_laser_tag.elf)
for entry in "${images[@]}"; do
  problem=${entry%%:*}
  image=$build/${entry#*:}
  [ -f "$image" ] || { echo "$0: $image not built" >&2; exit 1; }
  arm-none-eabi-size "$image" | tail -1 >"$scratch/$problem.size"
  if [ "$problem" = beacon ]; then
    "$sextant" bench soak --target mps2-an500 --firmware "$image" --missions $seeds --dropout 0 --outliers 0 \
      --stuck 0 --delay 0 --nan 0 --progress-every 0 --json >"$scratch/$problem.json"
  else
    steps=10
    [ "$problem" = lightdark2d-policies ] && steps=50
    [ "$problem" = precise-beacon ] && steps=40
    [ "$problem" = rocksample-tours ] && steps=100
    [ "$problem" = laser-tag ] && steps=100
    for s in $(seq 1 $seeds); do
      "$sextant" pil --problem "$problem" --target mps2-an500 --firmware "$image" --seed "$s" --steps $steps --json \
        2>"$scratch/$problem.$s.err"
      grep -o 'stack used [0-9]*' "$scratch/$problem.$s.err" | grep -o '[0-9]*$' >>"$scratch/$problem.stack"
    done >"$scratch/$problem.jsonl"
  fi
done
python3 - "$scratch" "$reserve" $seeds <<'PY'
import json, statistics, sys
scratch, reserve, seeds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
print("| image, profile | flash (text + data) | RAM (data + bss + stack reserve) | stack used | "
      "instructions per session: median | max | goal without collision | mean reward |")
print("|---|---|---|---|---|---|---|---|")
for problem in ("beacon", "tiger", "lightdark", "lightdark2d-policies", "precise-beacon", "rocksample-tours",
                "laser-tag"):
    text, data, bss = (int(x) for x in open(f"{scratch}/{problem}.size").read().split()[:3])
    ram = data + bss + reserve
    if problem == "beacon":
        soak = json.load(open(f"{scratch}/beacon.json"))
        ins = soak["instructions_per_plan"]
        profile, stack = soak["firmware"]["profile"], soak["image_stack_used_bytes"]["after_last_mission"]
        median, top = f"{ins['median']:,.0f}", f"{ins['max']:,.0f}"
        per = soak["per_mission"]
        goal = f"{soak['goal_without_collision']}/{len(per)}"
        reward = sum(p["total_reward"] for p in per) / len(per)
    else:
        runs = [json.loads(line) for line in open(f"{scratch}/{problem}.jsonl")]
        assert len(runs) == seeds, problem
        profile = runs[0]["firmware"]["profile"]
        stack = max(int(x) for x in open(f"{scratch}/{problem}.stack").read().split())
        medians = [r["instructions_per_plan"]["median"] for r in runs]
        median = f"{statistics.median(medians):,.0f} (median of the missions' medians)"
        top = f"{max(r['instructions_per_plan']['max'] for r in runs):,.0f}"
        # lightdark2d and precise beacon pay +100 at the goal and -100 for a
        # collision, either of which ends the mission, and -1 per step:
        # positive means the goal.
        events = problem in ("lightdark2d-policies", "precise-beacon")
        goal = f"{sum(r['total_reward'] > 0 for r in runs)}/{len(runs)}" if events else "-"
        if problem == "laser-tag":  # the tag ends a mission: the goal column counts the tagged ones
            goal = f"{sum(r['steps'] < 100 for r in runs)}/{len(runs)}"
        reward = sum(r["total_reward"] for r in runs) / len(runs)
    print(f"| {problem}, {profile} | {text + data:,} B | {ram:,} B = {100 * ram / 524288:.0f}% of 512 KiB "
          f"| {stack:,} of {reserve:,} B | {median} | {top} | {goal} | {reward:.2f} |")
print(f"(seeds 1-{seeds}, no sensor faults; beacon: the default mission of 10 steps; tiger and lightdark: "
      "10 steps each; lightdark2d-policies: up to 50 steps, precise-beacon: up to 40, to the goal or a collision; rocksample-tours: up to 100, to the exit; "
      "laser-tag: up to 100, to the tag)")
PY
