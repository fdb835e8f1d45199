#!/usr/bin/env bash
# Determinism across targets: the same seed must give the same actions (and
# the same total reward, to the last printed digit) on x86 (the mission
# application in process, `sextant run --profile mcu`, and the Linux firmware
# built for the host behind the link), aarch64 (qemu-aarch64) and the
# Cortex-M7 (qemu-system-arm mps2-an500). Runs several seeds, with sensor faults on so
# that the gate and the sensor-loss logic take part. The Linux images plan on
# worker threads: each runs with its default count (every core) and with a
# fixed one (SEXTANT_THREADS: 1 on x86, 4 under qemu-aarch64), which must not
# change an action.
# Exits 77 (ctest: skipped) when the host's sextant or the aarch64 image is
# not built: they come from the host-debug and aarch64 presets' build trees.
#   compare_actions.sh SEXTANT AARCH64_IMAGE M7_IMAGE
set -euo pipefail
sextant=$1
aarch64_image=$2
m7_image=$3
[ -x "$sextant" ] || {
  echo "skipped: host sextant not built ($sextant); build the host-debug preset first (toolchain/test.sh does)" >&2
  exit 77
}
[ -f "$aarch64_image" ] || {
  echo "skipped: aarch64 firmware image not built ($aarch64_image); build the aarch64 preset first (toolchain/test.sh does)" >&2
  exit 77
}
[ -f "$m7_image" ] || { echo "FAIL: $m7_image not found" >&2; exit 1; }
extract() { grep -o '"actions":\[[^]]*\]' <<<"$1"; grep -o '"total_reward":[^,}]*' <<<"$1"; }
failures=0
for seed in 1 2 3 4; do
  flags=(--seed "$seed" --steps 14 --dropout 0.2 --outliers 0.05 --json)
  in_process=$(extract "$("$sextant" run --profile mcu "${flags[@]}" 2>/dev/null)")
  native=$(extract "$("$sextant" pil --target native "${flags[@]}")")
  native_serial=$(extract "$(SEXTANT_THREADS=1 "$sextant" pil --target native "${flags[@]}")")
  aarch64=$(extract "$("$sextant" pil --target aarch64 --firmware "$aarch64_image" "${flags[@]}")")
  aarch64_4_threads=$(extract "$(SEXTANT_THREADS=4 "$sextant" pil --target aarch64 --firmware "$aarch64_image" "${flags[@]}")")
  m7=$(extract "$("$sextant" pil --target mps2-an500 --firmware "$m7_image" "${flags[@]}")")
  echo "seed $seed: x86 in process: $in_process" | tr '\n' ' '; echo
  for name in native native_serial aarch64 aarch64_4_threads m7; do
    if [ "${!name}" != "$in_process" ]; then
      echo "FAIL: seed $seed: $name differs: ${!name}" | tr '\n' ' ' >&2; echo >&2
      failures=$((failures + 1))
    fi
  done
done
[ "$failures" -eq 0 ] && echo "ok: the same actions on x86, aarch64 and the Cortex-M7"
exit "$failures"
