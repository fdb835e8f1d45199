#!/usr/bin/env bash
# Determinism across targets: the same seed must give the same actions (and
# the same total reward, to the last printed digit) from the mission in
# process with the images' settings (`sextant run --problem P --profile mcu`,
# x86) and from the problem's firmware image behind the link: the Linux image
# built for the host (native), the aarch64 image under qemu-aarch64 and the
# Cortex-M7 image under qemu-system-arm mps2-an500. The Linux images plan on
# worker threads: each runs with its default count (every core) and with a
# fixed one (SEXTANT_THREADS: 1 natively, 4 under qemu-aarch64), which must
# not change an action. The beacon mission's world is the host's beacon
# simulator, whose sensor faults (FLAGS, e.g. --dropout) bring the gate and
# the sensor-loss logic in; a problem whose world is its model runs that
# world on the host in every case (firmware/model_world.hpp), so only where
# the mission loop runs differs.
#   compare_actions.sh SEXTANT PROBLEM NATIVE_IMAGE AARCH64_IMAGE M7_IMAGE SEEDS STEPS [FLAGS...]
# Exits 77 (ctest: skipped) when the host's sextant, its native image or the
# aarch64 image is not built: they come from the host-debug and aarch64
# presets' build trees.
sextant=$1
problem=$2
native_image=$3
aarch64_image=$4
m7_image=$5
seeds=$6
steps=$7
shift 7
source "$(dirname "$0")/lib.sh"
skip_unless_built "$sextant" "host sextant" host-debug
skip_unless_built "$native_image" "the native $problem image" host-debug
skip_unless_built "$aarch64_image" "the aarch64 $problem image" aarch64
require_file "$m7_image"
failures=0
for seed in $(seq 1 "$seeds"); do
  flags=(--problem "$problem" --seed "$seed" --steps "$steps" --json "$@")
  in_process=$(actions_and_reward "$("$sextant" run --profile mcu "${flags[@]}" 2>/dev/null)")
  native=$(pil_actions "$sextant" "$native_image" --target native "${flags[@]}")
  native_serial=$(SEXTANT_THREADS=1 pil_actions "$sextant" "$native_image" --target native "${flags[@]}")
  aarch64=$(pil_actions "$sextant" "$aarch64_image" --target aarch64 "${flags[@]}")
  aarch64_4_threads=$(SEXTANT_THREADS=4 pil_actions "$sextant" "$aarch64_image" --target aarch64 "${flags[@]}")
  m7=$(pil_actions "$sextant" "$m7_image" --target mps2-an500 "${flags[@]}")
  echo "seed $seed: x86 in process: $in_process" | tr '\n' ' '; echo
  [ -n "$in_process" ] || { echo "FAIL: seed $seed: no actions from run" >&2; failures=$((failures + 1)); }
  for name in native native_serial aarch64 aarch64_4_threads m7; do
    if [ "${!name}" != "$in_process" ]; then
      echo "FAIL: seed $seed: $name differs: ${!name}" | tr '\n' ' ' >&2; echo >&2
      failures=$((failures + 1))
    fi
  done
done
[ "$failures" -eq 0 ] && echo "ok: $problem: the same actions on x86, aarch64 and the Cortex-M7"
exit "$failures"
