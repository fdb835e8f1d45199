# Helpers for tests/cli/test_*.sh (see CMakeLists.txt here for the
# convention). Source it first thing: `source "$(dirname "$0")/lib.sh"`.
# The test's first argument is the path of the `sextant` binary.
set -euo pipefail

SEXTANT="${1:?usage: bash $0 /path/to/sextant}"
SCRATCH="$(mktemp -d)"
trap 'rm -rf "$SCRATCH"' EXIT
: "${SEXTANT_SOURCE_DIR:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# run_sextant ARGS...: runs the binary; stdout in $SCRATCH/out, stderr in
# $SCRATCH/err, the exit code in $status (never aborts the script).
run_sextant() {
  set +e
  "$SEXTANT" "$@" >"$SCRATCH/out" 2>"$SCRATCH/err"
  status=$?
  set -e
}

# expect_exit CODE ARGS...: runs the binary and fails unless it exits CODE.
expect_exit() {
  local want="$1"
  shift
  run_sextant "$@"
  if [[ "$status" != "$want" ]]; then
    echo "--- stderr:" >&2
    head -c 2000 "$SCRATCH/err" >&2 || true
    fail "sextant $* exited $status, expected $want"
  fi
}

# expect_contains FILE TEXT: fails unless FILE contains TEXT (fixed string).
expect_contains() {
  grep -qF -- "$2" "$1" || fail "$(basename "$1") does not contain '$2': $(head -c 500 "$1")"
}

# json_get EXPR: prints the Python expression EXPR over d, the JSON object of
# $SCRATCH/out (the last run's stdout).
json_get() { python3 -c "import json,sys; d=json.load(open('$SCRATCH/out')); print($1)"; }

# expect_same_as_full PROBLEM ARGS...: the focused planner's `plan` is
# certified with the full planner's action, and its 3-step `run` takes the
# full planner's actions (ARGS: the planner settings, the same for both).
expect_same_as_full() {
  local problem="$1"
  shift
  expect_exit 0 plan --problem "$problem" --planner full "$@" --json
  cp "$SCRATCH/out" "$SCRATCH/full_plan.json"
  expect_exit 0 plan --problem "$problem" --planner focused "$@" --json
  python3 - "$SCRATCH/full_plan.json" "$SCRATCH/out" <<'PY' || fail "$problem: the focused planner is not certified with the full planner's action"
import json, sys
full, focused = (json.load(open(p)) for p in sys.argv[1:3])
assert focused["certified"] and focused["action"] == full["action"], (full["action"], focused)
PY
  expect_exit 0 run --problem "$problem" --planner full "$@" --steps 3 --json
  cp "$SCRATCH/out" "$SCRATCH/full_run.json"
  expect_exit 0 run --problem "$problem" --planner focused "$@" --steps 3 --json
  python3 - "$SCRATCH/full_run.json" "$SCRATCH/out" <<'PY' || fail "$problem: the focused planner's mission differs from the full planner's"
import json, sys
full, focused = (json.load(open(p)) for p in sys.argv[1:3])
assert focused["planner"] == "focused" and focused["actions"] == full["actions"], (full["actions"], focused["actions"])
PY
}

# expect_repeatable_run ARGS...: `sextant ARGS` (a `run ... --json`) twice
# gives the same actions and the same discounted return; the first run's JSON
# is left in $SCRATCH/first.json for the caller's own checks.
expect_repeatable_run() {
  expect_exit 0 "$@"
  cp "$SCRATCH/out" "$SCRATCH/first.json"
  expect_exit 0 "$@"
  python3 - "$SCRATCH/first.json" "$SCRATCH/out" <<'PY' || fail "sextant $*: not repeatable"
import json, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2]))
assert a["actions"] == b["actions"] and a["discounted_return"] == b["discounted_return"], (a, b)
PY
}
