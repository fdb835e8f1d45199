#!/usr/bin/env bash
# sextant pil --problem tiger (and lightdark, lightdark2d-policies,
# precise-beacon, rocksample-tours, laser-tag): the problem's image (next to this
# sextant) flies on a world that is the model, on the host, and gives the
# actions of the same mission in process with the image's settings (run
# --profile mcu); an image of another application is refused before any
# tick, both named (docs/cli.md).
source "$(dirname "$0")/lib.sh"
dir="$(dirname "$SEXTANT")"
tiger_image="$dir/sextant_firmware_linux_tiger"
beacon_image="$dir/sextant_firmware_linux"
[[ -x "$tiger_image" ]] || fail "the native tiger firmware $tiger_image is not built (target sextant_firmware_linux_tiger)"
[[ -x "$beacon_image" ]] || fail "the native firmware $beacon_image is not built (target sextant_firmware_linux)"

extract() { grep -o '"actions":\[[^]]*\]' "$1"; grep -o '"total_reward":[^,}]*' "$1"; }
# pil_matches_run PROBLEM APPLICATION SEED STEPS: the native image of
# APPLICATION flies PROBLEM with the actions and the total reward of `run
# --profile mcu` for the same seed; the image's JSON is left in pil.json and
# its actions and reward in $pil.
pil_matches_run() {
  local problem=$1 application=$2 seed=$3 steps=$4 image="$dir/sextant_firmware_linux_$2"
  [[ -x "$image" ]] || fail "the native $application firmware $image is not built"
  expect_exit 0 pil --problem "$problem" --target native --seed "$seed" --steps "$steps" --json
  expect_contains "$SCRATCH/out" "\"application\":\"$application\""
  cp "$SCRATCH/out" "$SCRATCH/pil.json"
  pil=$(extract "$SCRATCH/pil.json")
  expect_exit 0 run --problem "$problem" --profile mcu --seed "$seed" --steps "$steps" --json
  local run
  run=$(extract "$SCRATCH/out")
  [[ -n "$pil" && "$pil" == "$run" ]] || fail "$problem seed $seed: pil and run --profile mcu differ: $pil vs $run"
}

flown=()
for seed in 1 5; do
  pil_matches_run tiger tiger "$seed" 12
  expect_contains "$SCRATCH/pil.json" '"problem":"tiger"'
  expect_contains "$SCRATCH/pil.json" '"profile":"mcu"'
  expect_contains "$SCRATCH/pil.json" '"steps":12'
  flown+=("$pil")
done
# The comparison must be able to fail: the actions depend on the seed.
[[ "${flown[0]}" != "${flown[1]}" ]] || fail "seeds 1 and 5 fly the same actions: the comparison shows nothing"
# LightDark1D, whose reading is a double.
for seed in 1 2; do pil_matches_run lightdark lightdark "$seed" 16; done
expect_exit 1 pil --problem lightdark --target native --firmware "$tiger_image" --steps 3
expect_contains "$SCRATCH/err" "the firmware runs the tiger application (profile mcu), not lightdark"
# LightDark2D with its frontier policies, on the lightdark2d application's
# image: the reading is 24 bytes, and the mission ends at the goal (+100)
# before the 40 steps run out.
pil_matches_run lightdark2d-policies lightdark2d 2 40
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if j['total_reward'] > 0 and j['steps'] < 40 else 1)" \
  "$SCRATCH/pil.json" || fail "lightdark2d seed 2 did not reach the goal: $pil"
expect_exit 2 run --problem lightdark2d --profile mcu --steps 3
# Precise beacon: 9 actions, on capacities of its own.
pil_matches_run precise-beacon precise_beacon 2 6
# RockSample(7, 8) with its tours: 13 actions, a reading that is an int, a
# filter of the 256 rock configurations.
pil_matches_run rocksample-tours rocksample 3 6
# Laser Tag: 5 actions, a reading of eight bytes, a filter of 200 particles.
pil_matches_run laser-tag laser_tag 2 6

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
json_get '[p["commands"] for p in d["problems"] if p["name"] == "tiger"][0] == ["plan", "run", "pil"]' | grep -q True ||
  fail "problems --json: tiger's commands lack pil: $(cat "$SCRATCH/out")"
echo "ok"
