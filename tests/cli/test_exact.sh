# `sextant exact`: the JSON contract of docs/cli.md, agreement of the two planners
# on Tiger, the labelled paper rule, and the exit codes for bad input.
source "$(dirname "$0")/lib.sh"

tiger="$SEXTANT_SOURCE_DIR/examples/tiger.pomdp"

# Full planner: Q*(b0, listen) at L = 3 is the published 1.79554421875.
expect_exit 0 exact --pomdp "$tiger" --depth 3 --planner full --json
[[ "$(json_get 'd["planner"]')" == full ]] || fail "planner key"
[[ "$(json_get 'd["action"]')" == 0 ]] || fail "full planner should choose listen"
[[ "$(json_get 'round(d["q"][0], 9)')" == 1.795544219 ]] || fail "Q*(listen) at L=3: $(json_get 'd["q"][0]')"
json_get 'd["time_s"] >= 0' | grep -q True || fail "time_s"

# Adaptive planner: certified, same action, bounds bracket Q* at every iteration.
for rule in certified blind; do
  for strategy in gap random; do
    expect_exit 0 exact --pomdp "$tiger" --depth 3 --strategy "$strategy" --lb-rule "$rule" --json
    [[ "$(json_get 'd["planner"]')" == adaptive ]] || fail "planner key"
    [[ "$(json_get 'd["certified"]')" == True ]] || fail "$strategy/$rule: not certified"
    [[ "$(json_get 'd["action"]')" == 0 ]] || fail "$strategy/$rule: wrong action"
    json_get 'd["regret_bound"] < 0' | grep -q True || fail "a certified regret bound is negative"
    json_get 'all(it["lb"][0] <= 1.79554421875 + 1e-9 <= it["ub"][0] + 2e-9 for it in d["iterations"])' \
      | grep -q True || fail "$strategy/$rule: bounds do not bracket Q*(listen)"
    json_get 'all(set(it) >= {"ub", "lb", "original_nodes", "time_s"} for it in d["iterations"])' \
      | grep -q True || fail "iteration keys"
  done
done

# tau_O is iteration 0 of the gap strategy: no original node yet.
expect_exit 0 exact --pomdp "$tiger" --depth 2 --json
[[ "$(json_get 'd["iterations"][0]["original_nodes"]')" == 0 ]] || fail "iteration 0 should be tau_O"

# The paper's rule is labelled as not guaranteed, in JSON and in text.
expect_exit 0 exact --pomdp "$tiger" --depth 2 --lb-rule paper --json
[[ "$(json_get 'd["lb_is_guaranteed"]')" == False ]] || fail "paper rule must say it is not guaranteed"
expect_exit 0 exact --pomdp "$tiger" --depth 2 --lb-rule paper
expect_contains "$SCRATCH/out" "not a guaranteed bound"

# Text output names the actions.
expect_exit 0 exact --pomdp "$tiger" --depth 2
expect_contains "$SCRATCH/out" "certified: listen"

# Both planners on worker threads: the same results for every count, and the
# JSON says how many planned.
expect_exit 0 random-pomdp --states 12 --actions 3 --observations 3 --seed 4
cp "$SCRATCH/out" "$SCRATCH/random12.pomdp"
for n in 1 2 3; do
  expect_exit 0 exact --pomdp "$SCRATCH/random12.pomdp" --depth 4 --planner full --threads "$n" --json
  [[ "$(json_get 'd["threads"]')" == "$n" ]] || fail "exact --threads $n: threads"
  json_get 'd["q"]' >"$SCRATCH/q-$n"
done
cmp -s "$SCRATCH/q-1" "$SCRATCH/q-2" && cmp -s "$SCRATCH/q-1" "$SCRATCH/q-3" || fail "exact --threads: Q* differs"
# Adaptive: everything but the times, every iteration's bounds and counts included.
without_times='{k: v for k, v in d.items() if k != "time_s" and k != "threads"} | {"iterations": [{k: v for k, v in it.items() if k != "time_s"} for it in d["iterations"]]}'
expect_exit 0 random-pomdp --states 3 --actions 2 --observations 20 --seed 2
cp "$SCRATCH/out" "$SCRATCH/experiment1.pomdp"
for args in "--pomdp $SCRATCH/random12.pomdp --depth 4" "--pomdp $SCRATCH/experiment1.pomdp --depth 3" \
  "--pomdp $SCRATCH/experiment1.pomdp --depth 3 --strategy random --stored-depth 1" "--pomdp $tiger --depth 4"; do
  for n in 1 2 3; do
    expect_exit 0 exact $args --threads "$n" --json
    [[ "$(json_get 'd["threads"]')" == "$n" ]] || fail "exact $args --threads $n: threads"
    json_get "$without_times" >"$SCRATCH/adaptive-$n"
  done
  json_get 'len(d["iterations"]) > 1' | grep -q True || fail "exact $args: no refinement to compare"
  cmp -s "$SCRATCH/adaptive-1" "$SCRATCH/adaptive-2" && cmp -s "$SCRATCH/adaptive-1" "$SCRATCH/adaptive-3" ||
    fail "exact $args --threads: the adaptive results differ"
done
expect_exit 2 exact --pomdp "$tiger" --depth 2 --threads 0
# Unasked, the adaptive planner plans on one thread (its tasks are too small to gain).
expect_exit 0 exact --pomdp "$tiger" --depth 2 --json
[[ "$(json_get 'd["threads"]')" == "1" ]] || fail "exact: the adaptive planner's default thread count is not 1"

# Usage errors: 2. Bad files: 3, naming the file.
expect_exit 2 exact --pomdp "$tiger" --depth 99
expect_exit 2 exact --pomdp "$tiger" --depth 2 --planner bogus
expect_exit 2 exact --pomdp "$tiger" --depth 2 --initial-original-fraction 1.5
expect_exit 2 exact --depth 2
expect_exit 2 exact --pomdp "$tiger" --depth 2 --stored-depth 3
expect_exit 3 exact --pomdp "$SCRATCH/missing.pomdp" --depth 2
expect_contains "$SCRATCH/err" "missing.pomdp"
printf 'states: 2\nactions: 1\nobservations: 1\nT: 0\n0.5 0.4\n0.5 0.5\n' >"$SCRATCH/bad.pomdp"
expect_exit 3 exact --pomdp "$SCRATCH/bad.pomdp" --depth 2
expect_contains "$SCRATCH/err" "bad.pomdp:"
[[ ! -s "$SCRATCH/out" ]] || fail "nothing may be printed on stdout for a bad file"
