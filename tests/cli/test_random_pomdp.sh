# `sextant random-pomdp`: exit codes, reproducibility, the header comment,
# and nothing on stdout when the arguments are bad.
source "$(dirname "$0")/lib.sh"

base=(random-pomdp --states 4 --actions 3 --observations 2)

# Success, and the same seed gives a byte-identical file.
expect_exit 0 "${base[@]}" --seed 11
cp "$SCRATCH/out" "$SCRATCH/first.pomdp"
expect_exit 0 "${base[@]}" --seed 11
cmp -s "$SCRATCH/out" "$SCRATCH/first.pomdp" || fail "the same seed gave different files"
expect_exit 0 "${base[@]}" --seed 12
cmp -s "$SCRATCH/out" "$SCRATCH/first.pomdp" && fail "seeds 11 and 12 gave the same file"

# The header comment states the arguments and the distributions.
first="$SCRATCH/first.pomdp"
expect_contains "$first" "# sextant random-pomdp --states 4 --actions 3 --observations 2 --seed 11 --discount 0.95"
expect_contains "$first" "uniform on the probability simplex"
expect_contains "$first" "R(s,a): uniform in [0, 1]"
expect_contains "$first" "discount: 0.95"
expect_contains "$first" "states: 4"
[[ "$(grep -c '^R: ' "$first")" == 12 ]] || fail "expected one R: line per (a, s), 12 in all"
[[ "$(grep -c '^T: ' "$first")" == 3 ]] || fail "expected one T: matrix per action"

# Options are honoured.
expect_exit 0 "${base[@]}" --seed 1 --discount 0.5 --reward-min -3 --reward-max -2
expect_contains "$SCRATCH/out" "discount: 0.5"
expect_contains "$SCRATCH/out" "R(s,a): uniform in [-3, -2]"
awk '/^R: / { if ($NF < -3 || $NF > -2) bad = 1 } END { exit bad }' "$SCRATCH/out" || fail "a reward outside [-3, -2]"

# --help: exit 0, and it documents the reward default.
expect_exit 0 random-pomdp --help
expect_contains "$SCRATCH/out" "--reward-min"
expect_contains "$SCRATCH/out" "default [0, 1]"

# Usage errors: exit 2, a message naming the flag (and its range), no output.
check_usage() {
  local what="$1"
  shift
  expect_exit 2 "$@"
  [[ ! -s "$SCRATCH/out" ]] || fail "sextant $* wrote to stdout on a usage error"
  expect_contains "$SCRATCH/err" "$what"
}
check_usage "--states" random-pomdp --states 0 --actions 1 --observations 1 --seed 1
check_usage "--states" random-pomdp --states 5000 --actions 1 --observations 1 --seed 1
check_usage "--actions" random-pomdp --states 2 --actions 0 --observations 1 --seed 1
check_usage "--observations" random-pomdp --states 2 --actions 1 --observations -1 --seed 1
check_usage "--observations" random-pomdp --states 2 --actions 1 --observations x --seed 1
check_usage "--seed" random-pomdp --states 2 --actions 1 --observations 1
check_usage "--seed: expected an integer in [0, 18446744073709551615], got '-1'" \
  random-pomdp --states 2 --actions 1 --observations 1 --seed -1
check_usage "--seed" random-pomdp --states 2 --actions 1 --observations 1 --seed 18446744073709551616
check_usage "--discount: expected a number in (0, 1], got 0" "${base[@]}" --seed 1 --discount 0
check_usage "--discount: expected a number in (0, 1]" "${base[@]}" --seed 1 --discount 1.01
check_usage "--reward-max: expected a number >= --reward-min" "${base[@]}" --seed 1 --reward-min 2 --reward-max 1
check_usage "--reward-min: expected a number in [-1e12, 1e12]" "${base[@]}" --seed 1 --reward-min -1e13
check_usage "table entries" random-pomdp --states 4096 --actions 1024 --observations 2 --seed 1
check_usage "--bogus" "${base[@]}" --seed 1 --bogus
# The largest seed is fine.
expect_exit 0 "${base[@]}" --seed 18446744073709551615
echo "ok"
