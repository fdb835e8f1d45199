#!/usr/bin/env bash
# sextant pil --problem tiger (and lightdark, lightdark2d-policies, precise-beacon): the tiger image (next to this sextant) flies on
# a world that is the model, on the host, and gives the actions of the same
# mission in process with the image's settings (run --profile mcu); an image
# of another application is refused before any tick, both named (docs/cli.md).
source "$(dirname "$0")/lib.sh"
dir="$(dirname "$SEXTANT")"
tiger_image="$dir/sextant_firmware_linux_tiger"
beacon_image="$dir/sextant_firmware_linux"
[[ -x "$tiger_image" ]] || fail "the native tiger firmware $tiger_image is not built (target sextant_firmware_linux_tiger)"
[[ -x "$beacon_image" ]] || fail "the native firmware $beacon_image is not built (target sextant_firmware_linux)"

flown=()
extract() { grep -o '"actions":\[[^]]*\]' "$1"; grep -o '"total_reward":[^,}]*' "$1"; }
for seed in 1 5; do
  expect_exit 0 pil --problem tiger --target native --seed "$seed" --steps 12 --json
  expect_contains "$SCRATCH/out" '"problem":"tiger"'
  expect_contains "$SCRATCH/out" '"application":"tiger"'
  expect_contains "$SCRATCH/out" '"profile":"mcu"'
  expect_contains "$SCRATCH/out" '"steps":12'
  pil=$(extract "$SCRATCH/out")
  expect_exit 0 run --problem tiger --profile mcu --seed "$seed" --steps 12 --json
  run=$(extract "$SCRATCH/out")
  [[ -n "$pil" && "$pil" == "$run" ]] || fail "seed $seed: pil and run --profile mcu differ: $pil vs $run"
  flown+=("$pil")
done
# The comparison must be able to fail: the actions depend on the seed.
[[ "${flown[0]}" != "${flown[1]}" ]] || fail "seeds 1 and 5 fly the same actions: the comparison shows nothing"
# LightDark1D, whose reading is a double: the same actions and reward as in process.
lightdark_image="$dir/sextant_firmware_linux_lightdark"
[[ -x "$lightdark_image" ]] || fail "the native lightdark firmware $lightdark_image is not built"
for seed in 1 2; do
  expect_exit 0 pil --problem lightdark --target native --seed "$seed" --steps 16 --json
  expect_contains "$SCRATCH/out" '"application":"lightdark"'
  pil=$(extract "$SCRATCH/out")
  expect_exit 0 run --problem lightdark --profile mcu --seed "$seed" --steps 16 --json
  run=$(extract "$SCRATCH/out")
  [[ -n "$pil" && "$pil" == "$run" ]] || fail "lightdark seed $seed: pil and run --profile mcu differ: $pil vs $run"
done
expect_exit 1 pil --problem lightdark --target native --firmware "$tiger_image" --steps 3
expect_contains "$SCRATCH/err" "the firmware runs the tiger application (profile mcu), not lightdark"
# LightDark2D with its frontier policies, on the lightdark2d application's
# image: the reading is 24 bytes, and the mission ends at the goal.
lightdark2d_image="$dir/sextant_firmware_linux_lightdark2d"
[[ -x "$lightdark2d_image" ]] || fail "the native lightdark2d firmware $lightdark2d_image is not built"
expect_exit 0 pil --problem lightdark2d-policies --target native --seed 2 --steps 40 --json
expect_contains "$SCRATCH/out" '"application":"lightdark2d"'
pil=$(extract "$SCRATCH/out")
expect_exit 0 run --problem lightdark2d-policies --profile mcu --seed 2 --steps 40 --json
run=$(extract "$SCRATCH/out")
[[ -n "$pil" && "$pil" == "$run" ]] || fail "lightdark2d seed 2: pil and run --profile mcu differ: $pil vs $run"
# It reached the goal (+100) before the 40 steps ran out.
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if j['total_reward'] > 0 and j['steps'] < 40 else 1)" \
  "$SCRATCH/out" || fail "lightdark2d seed 2 did not reach the goal: $run"
expect_exit 2 run --problem lightdark2d --profile mcu --steps 3
# Precise beacon, 9 actions on capacities of its own: the same actions as in process.
precise_image="$dir/sextant_firmware_linux_precise_beacon"
[[ -x "$precise_image" ]] || fail "the native precise_beacon firmware $precise_image is not built"
expect_exit 0 pil --problem precise-beacon --target native --seed 2 --steps 6 --json
expect_contains "$SCRATCH/out" '"application":"precise_beacon"'
pil=$(extract "$SCRATCH/out")
expect_exit 0 run --problem precise-beacon --profile mcu --seed 2 --steps 6 --json
run=$(extract "$SCRATCH/out")
[[ -n "$pil" && "$pil" == "$run" ]] || fail "precise-beacon seed 2: pil and run --profile mcu differ: $pil vs $run"

# Every action is one of Tiger's three, and a planned cycle was timed by the image.
expect_exit 0 pil --problem tiger --target native --seed 2 --steps 6 --json
grep -qE '"actions":\[([012],?)+\]' "$SCRATCH/out" || fail "actions outside Tiger's: $(cat "$SCRATCH/out")"
expect_contains "$SCRATCH/out" '"plan_time_us":{'
expect_exit 0 pil --problem tiger --target native --seed 2 --steps 6
expect_contains "$SCRATCH/out" "target native: tiger: 6 steps"

# The wrong image: refused at the hello, exit 1, naming both applications.
expect_exit 1 pil --problem tiger --target native --firmware "$beacon_image" --steps 3
expect_contains "$SCRATCH/err" "the firmware runs the beacon application (profile mcu), not tiger"
expect_exit 1 pil --target native --firmware "$tiger_image" --steps 3
expect_contains "$SCRATCH/err" "the firmware runs the tiger application (profile mcu), not beacon"

# Tiger reads no scenario and has no faulty sensor.
expect_exit 2 pil --problem tiger --target native --scenario "$SEXTANT_SOURCE_DIR/examples/tiger.pomdp"
expect_exit 2 pil --problem tiger --target native --dropout 0.1
# A problem with no image: a usage error naming those that have one.
expect_exit 2 pil --problem tabular --target native
expect_contains "$SCRATCH/err" "problems with one: beacon, tiger, lightdark"
# sextant problems lists pil among tiger's commands.
expect_exit 0 problems --json
grep -qF '"commands":["plan","run","pil"],"inputs":"none (the model is fixed)","name":"tiger"' "$SCRATCH/out" ||
  fail "problems --json: tiger's commands lack pil: $(cat "$SCRATCH/out")"
echo "ok"
