#!/usr/bin/env bash
# What a planning deadline costs the default beacon mission: paired seeds
# flown without a deadline and with each deadline T (milliseconds, on a clock
# that runs in real time), on one core (`taskset -c CORE` when taskset exists,
# and --threads 1) or, with THREADS=N, on N worker threads and every core.
# Per T: the mean total reward and its paired difference
# from the unlimited runs with a 95% confidence interval (1.96 standard errors
# of the per-seed differences), that difference relative to the unlimited
# mean, the missions whose actions are all the unlimited ones, collisions, and
# the mean planning time per step (a session reads its deadline between
# trials, so it can overrun by one trial).
#
#   toolchain/deadline_sweep.sh [SEXTANT] [SEEDS] [T ...]
#
# SEXTANT defaults to build/host-release/sextant, SEEDS to 20, T to 2 3 4 8.
# PLANNER (default focused) picks the planner, CORE (default 1) the core,
# THREADS (default 1) the planner's worker threads.
# The times, and so the rewards under a deadline, depend on this machine and
# its load: run it on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/host-release/sextant}
seeds=${2:-20}
shift $(($# < 2 ? $# : 2))
deadlines=("$@")
[[ ${#deadlines[@]} -gt 0 ]] || deadlines=(2 3 4 8)
planner=${PLANNER:-focused}
core=${CORE:-1}
threads=${THREADS:-1}
case $threads in '' | *[!0-9]* | 0) echo "deadline_sweep.sh: THREADS: expected a whole number >= 1, got '$threads'" >&2; exit 2 ;; esac
[[ -x "$bin" ]] || { echo "deadline_sweep.sh: $bin not found (run toolchain/main.sh first)" >&2; exit 2; }
case $seeds in '' | *[!0-9]* | 0) echo "deadline_sweep.sh: SEEDS: expected a whole number >= 1, got '$seeds'" >&2; exit 2 ;; esac
[[ $seeds -ge 2 ]] || { echo "deadline_sweep.sh: SEEDS: at least 2 for a confidence interval" >&2; exit 2; }
for t in "${deadlines[@]}"; do
  [[ $t =~ ^[0-9]+([.][0-9]+)?$ && $t != 0 && ! $t =~ ^0+([.]0*)?$ ]] ||
    { echo "deadline_sweep.sh: deadline '$t': expected a positive number of milliseconds" >&2; exit 2; }
done
pin=()
[[ $threads -eq 1 ]] && command -v taskset >/dev/null && pin=(taskset -c "$core")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fly() {  # fly T FILE: one JSON line per seed
  for s in $(seq 1 "$seeds"); do
    "${pin[@]}" "$bin" run --planner "$planner" --threads "$threads" --deadline-ms "$1" --seed "$s" --json 2>/dev/null
    echo
  done >"$2"
}
where="one core"
[[ $threads -eq 1 ]] || where="$threads threads"
echo "planner $planner, $seeds seeds, $where ($(nproc) cores on this machine), $(date -u +%Y-%m-%d)" >&2
fly 0 "$out/unlimited.jsonl"
for t in "${deadlines[@]}"; do
  echo "deadline $t ms ..." >&2
  fly "$t" "$out/$t.jsonl"
done
python3 - "$out" "${deadlines[@]}" <<'PY'
import json, math, os, statistics, sys
out, deadlines = sys.argv[1], sys.argv[2:]
def load(name):
    with open(os.path.join(out, name + ".jsonl")) as f:
        return [json.loads(line) for line in f if line.strip()]
base = load("unlimited")
mean_base = statistics.mean(r["total_reward"] for r in base)
def row(label, runs):
    d = [r["total_reward"] - b["total_reward"] for r, b in zip(runs, base)]
    ci = 1.96 * statistics.stdev(d) / math.sqrt(len(d))
    same = sum(r["actions"] == b["actions"] for r, b in zip(runs, base))
    per_step = statistics.mean(r["planning_time_s"] / max(1, r["steps"]) for r in runs) * 1e3
    print(f"| {label} | {statistics.mean(r['total_reward'] for r in runs):.2f} | {statistics.mean(d):+.2f} +- {ci:.2f} "
          f"| {100 * statistics.mean(d) / mean_base:+.2f}% | {same}/{len(runs)} | {sum(r['collisions'] for r in runs)} "
          f"| {per_step:.2f} |")
print("| deadline | mean reward | paired difference (95% CI) | relative | same actions | collisions | plan ms per step |")
print("|---|---|---|---|---|---|---|")
row("none", base)
for t in deadlines:
    row(f"{t} ms", load(t))
PY
