# Helpers for the check scripts here. Source it after reading the arguments:
#   source "$(dirname "$0")/lib.sh"
# The checks drive images with builds from other presets' trees (the host's
# sextant, the aarch64 images). A missing one skips the check (exit 77,
# ctest's SKIP_RETURN_CODE) and says what to build; a missing image of this
# very build tree is a failure.
set -euo pipefail

# skip_unless_built PATH WHAT PRESET: exits 77 unless PATH exists.
skip_unless_built() {
  [ -e "$1" ] && return 0
  echo "skipped: $2 not built ($1); build the $3 preset first (toolchain/test.sh does)" >&2
  exit 77
}

# require_file PATH: fails unless PATH exists.
require_file() {
  [ -f "$1" ] && return 0
  echo "FAIL: $1 not found" >&2
  exit 1
}

# A scratch directory for the check's outputs, removed on exit.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# actions_and_reward JSON: the actions and the total reward of a run or pil
# report, the two things every target must reproduce exactly; empty when the
# run failed, so that the comparison reports it instead of the shell exiting.
actions_and_reward() {
  grep -o '"actions":\[[^]]*\]' <<<"$1" || true
  grep -o '"total_reward":[^,}]*' <<<"$1" || true
}

# pil_actions SEXTANT IMAGE ARGS...: actions_and_reward of `sextant pil
# --firmware IMAGE ARGS...` (the target and the mission's flags in ARGS).
pil_actions() {
  local sextant=$1 image=$2
  shift 2
  actions_and_reward "$("$sextant" pil --firmware "$image" "$@" 2>/dev/null)"
}
