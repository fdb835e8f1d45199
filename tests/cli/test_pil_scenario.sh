#!/usr/bin/env bash
# sextant pil --scenario: the scenario's mission is uploaded to the firmware
# (the native image, next to this sextant) and flown; a scenario beyond the
# images' capacities is refused before anything runs (docs/cli.md).
source "$(dirname "$0")/lib.sh"
data="$SEXTANT_SOURCE_DIR/tests/data/scenarios/good"
image="$(dirname "$SEXTANT")/sextant_firmware_linux"
[[ -x "$image" ]] || fail "the native firmware $image is not built (target sextant_firmware_linux)"

# Another goal, behind the start (-3, 4), two beacons, one obstacle: a
# firmware still flying the built-in mission heads for (5, 5) and never gets there.
west="$data/west_goal_two_beacons.json"
expect_exit 0 pil --target native --scenario "$west" --seed 1 --json
expect_contains "$SCRATCH/out" '"reached_goal":true'
pil_actions=$(grep -o '"actions":\[[^]]*\]' "$SCRATCH/out")
# The same mission in process with the images' settings: the same actions.
expect_exit 0 run --profile mcu --scenario "$west" --seed 1 --json
run_actions=$(grep -o '"actions":\[[^]]*\]' "$SCRATCH/out")
[[ -n "$pil_actions" && "$pil_actions" == "$run_actions" ]] ||
  fail "pil and run --profile mcu differ: $pil_actions vs $run_actions"

# Beyond the mcu profile's capacities (4 beacons, 8 obstacles): exit 3, the capacity named.
expect_exit 3 pil --target native --scenario "$data/five_beacons.json"
expect_contains "$SCRATCH/err" "five_beacons.json: beacons: expected at most 4 entries (the capacity of the firmware images' mcu profile), got 5"
expect_exit 3 pil --target native --scenario "$data/nine_obstacles.json"
expect_contains "$SCRATCH/err" "nine_obstacles.json: obstacles: expected at most 8 entries (the capacity of the firmware images' mcu profile), got 9"
# The same files are fine for the in-process mission (the default profile holds 8 and 16).
expect_exit 0 run --scenario "$data/five_beacons.json" --steps 1 --json
echo "ok"
