#!/usr/bin/env bash
# Determinism across targets for a problem whose world is its model: the same
# seed must give the same actions and total reward from the mission in
# process with the images' settings (`sextant run --problem P --profile mcu`,
# x86) and from the problem's firmware image behind the link: the Linux image
# built for the host (native), the aarch64 image under qemu-aarch64 (with its
# default worker count and with SEXTANT_THREADS=4) and the Cortex-M7 image
# under qemu-system-arm mps2-an500. The world runs on the host in every case
# (firmware/model_world.hpp), so only where the mission loop runs differs.
# Exits 77 (ctest: skipped) when the host's sextant, its native image of the
# problem or the aarch64 image is not built: they come from the host-debug
# and aarch64 presets' build trees.
#   compare_model_actions.sh SEXTANT PROBLEM AARCH64_IMAGE M7_IMAGE
set -euo pipefail
sextant=$1
problem=$2
aarch64_image=$3
m7_image=$4
native_image="$(dirname "$sextant")/sextant_firmware_linux_$problem"
[ -x "$sextant" ] || {
  echo "skipped: host sextant not built ($sextant); build the host-debug preset first (toolchain/test.sh does)" >&2
  exit 77
}
[ -x "$native_image" ] || {
  echo "skipped: the native $problem image not built ($native_image); build the host-debug preset first" >&2
  exit 77
}
[ -f "$aarch64_image" ] || {
  echo "skipped: aarch64 $problem image not built ($aarch64_image); build the aarch64 preset first (toolchain/test.sh does)" >&2
  exit 77
}
[ -f "$m7_image" ] || { echo "FAIL: $m7_image not found" >&2; exit 1; }
extract() { grep -o '"actions":\[[^]]*\]' <<<"$1"; grep -o '"total_reward":[^,}]*' <<<"$1"; }
failures=0
for seed in 1 2 3; do
  flags=(--problem "$problem" --seed "$seed" --steps 12 --json)
  in_process=$(extract "$("$sextant" run --profile mcu "${flags[@]}" 2>/dev/null)")
  native=$(extract "$("$sextant" pil --target native --firmware "$native_image" "${flags[@]}" 2>/dev/null)")
  aarch64=$(extract "$("$sextant" pil --target aarch64 --firmware "$aarch64_image" "${flags[@]}" 2>/dev/null)")
  aarch64_4_threads=$(extract "$(SEXTANT_THREADS=4 "$sextant" pil --target aarch64 --firmware "$aarch64_image" \
    "${flags[@]}" 2>/dev/null)")
  m7=$(extract "$("$sextant" pil --target mps2-an500 --firmware "$m7_image" "${flags[@]}" 2>/dev/null)")
  echo "seed $seed: x86 in process: $in_process" | tr '\n' ' '; echo
  [ -n "$in_process" ] || { echo "FAIL: seed $seed: no actions from run" >&2; failures=$((failures + 1)); }
  for name in native aarch64 aarch64_4_threads m7; do
    if [ "${!name}" != "$in_process" ]; then
      echo "FAIL: seed $seed: $name differs: ${!name}" | tr '\n' ' ' >&2; echo >&2
      failures=$((failures + 1))
    fi
  done
done
[ "$failures" -eq 0 ] && echo "ok: $problem: the same actions on x86, aarch64 and the Cortex-M7"
exit "$failures"
