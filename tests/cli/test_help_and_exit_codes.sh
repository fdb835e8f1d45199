# The contract's exit codes at the top level (docs/cli.md): every subcommand (and
# every `bench` benchmark) answers --help with exit 0 and help text on stdout,
# and an unknown flag with exit 2 and a message on stderr. The lists are read
# from `sextant --help` and `sextant bench --help`, so a new subcommand is
# covered without editing this file.
source "$(dirname "$0")/lib.sh"

expect_exit 0 --help
expect_contains "$SCRATCH/out" "Subcommands:"
# Subcommand names: the indented first words of the lines after "Subcommands:".
mapfile -t subcommands < <(awk '/^Subcommands:/ { on = 1; next } on && /^  [a-z]/ { print $1 }' "$SCRATCH/out")
(( ${#subcommands[@]} >= 7 )) || fail "expected at least 7 subcommands in 'sextant --help', got ${#subcommands[@]}"
# (A word match in bash, not `printf | grep -q`: under pipefail, grep -q
# leaving at its first match can kill printf with SIGPIPE and fail the check.)
for required in random-pomdp exact plan run pil deploy bench; do
  [[ " ${subcommands[*]} " == *" $required "* ]] || fail "'sextant --help' does not list $required"
done

expect_exit 0 bench --help
mapfile -t benchmarks < <(awk '/^Benchmarks:/ { on = 1; next } on && /^  [a-z]/ { print $1 }' "$SCRATCH/out")
(( ${#benchmarks[@]} >= 3 )) || fail "expected at least 3 benchmarks in 'sextant bench --help', got ${#benchmarks[@]}"

commands=("${subcommands[@]}")
for b in "${benchmarks[@]}"; do commands+=("bench $b"); done

failures=0
checks=$(( 2 * ${#commands[@]} ))
for c in "${commands[@]}"; do
  read -r -a words <<<"$c"
  run_sextant "${words[@]}" --help
  if [[ "$status" != 0 || ! -s "$SCRATCH/out" ]]; then
    echo "FAIL: 'sextant $c --help' exited $status (expected 0 with help on stdout): $(head -c 300 "$SCRATCH/err")" >&2
    failures=$((failures + 1))
  fi
  cp "$SCRATCH/out" "$SCRATCH/help"
  run_sextant "${words[@]}" --no-such-flag-xyz
  if [[ "$status" != 2 || ! -s "$SCRATCH/err" ]]; then
    echo "FAIL: 'sextant $c --no-such-flag-xyz' exited $status (expected 2 with a message on stderr)" >&2
    failures=$((failures + 1))
  fi
  # Values CLI11 alone would let through: an unsigned --seed wraps "-1" into
  # 2^64 - 1, and a range check passes NaN. A command whose help lists one of
  # these options must refuse such values (exit 2, naming the option).
  for bad in "--seed -1" "--seed 18446744073709551616" "--seed 1x" "--deadline-ms nan" "--deadline-ms inf" \
             "--initial-original-fraction nan" "--timeout nan" "--min-time-ms -inf" "--dropout nan" \
             "--outliers nan" "--nan nan" "--stuck nan" "--delay nan"; do
    read -r option value <<<"$bad"
    grep -qE -- "^ +$option( |,)" "$SCRATCH/help" || continue
    checks=$((checks + 1))
    run_sextant "${words[@]}" "$option" "$value"
    if [[ "$status" != 2 ]] || ! grep -qF -- "$option" "$SCRATCH/err"; then
      echo "FAIL: 'sextant $c $option $value' exited $status (expected 2 naming $option): $(head -c 300 "$SCRATCH/err")" >&2
      failures=$((failures + 1))
    fi
  done
done

# Top level: no subcommand or an unknown one is a usage error.
expect_exit 2
expect_exit 2 no-such-subcommand
expect_contains "$SCRATCH/err" "no-such-subcommand"
expect_exit 2 bench no-such-benchmark

(( failures == 0 )) || fail "$failures of $checks checks failed"
echo "ok: ${#commands[@]} commands, $checks checks"
