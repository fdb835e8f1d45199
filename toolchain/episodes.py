#!/usr/bin/env python3
"""Closed-loop episodes of a model-world problem on paired seeds.

Runs `sextant run --problem P --json ...` once per seed (1..N unless --first
says otherwise) with the planner options given after `--`, and prints the mean
discounted return with a 95% confidence interval (normal approximation,
1.96 standard errors), the mean steps per episode and the mean and largest
time of one cycle (read from the per-step lines on stderr). The same seeds
give every planner the same worlds, so two runs of this script with different
planner options are a paired comparison (the per-seed returns are printed
with --per-seed).

  python3 toolchain/episodes.py --sextant build/host-release/sextant \\
      --problem rocksample --episodes 100 -- --planner full --depth 2 --obs-samples 4 --particles 100 --steps 100
"""
import argparse
import json
import math
import re
import subprocess
import sys

CYCLE = re.compile(r"cycle ([0-9.]+) s")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sextant", required=True, help="the sextant binary (a Release build for times)")
    parser.add_argument("--problem", required=True)
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--first", type=int, default=1, help="the first seed")
    parser.add_argument("--per-seed", action="store_true", help="print each seed's return")
    parser.add_argument("rest", nargs=argparse.REMAINDER, help="-- then the options of sextant run")
    args = parser.parse_args()
    if args.episodes < 1:
        parser.error("--episodes: at least 1")
    extra = args.rest[1:] if args.rest[:1] == ["--"] else args.rest

    returns, steps, cycles = [], [], []
    for seed in range(args.first, args.first + args.episodes):
        cmd = [args.sextant, "run", "--problem", args.problem, "--seed", str(seed), "--json"] + extra
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            sys.stderr.write("seed %d: %s exited %d\n%s" % (seed, " ".join(cmd), p.returncode, p.stderr))
            return 1
        j = json.loads(p.stdout)
        returns.append(j["discounted_return"])
        steps.append(j["steps"])
        cycles += [float(c) for c in CYCLE.findall(p.stderr)]
        if args.per_seed:
            print("seed %d: discounted return %.4f in %d steps" % (seed, returns[-1], steps[-1]))
        sys.stderr.write("\r%d/%d episodes" % (len(returns), args.episodes))
    sys.stderr.write("\n")
    n = len(returns)
    mean = sum(returns) / n
    sd = math.sqrt(sum((r - mean) ** 2 for r in returns) / (n - 1)) if n > 1 else 0.0
    half = 1.96 * sd / math.sqrt(n)
    print("%s: %d episodes (seeds %d..%d): discounted return %.2f +- %.2f (95%% CI), "
          "%.1f steps per episode; cycle time mean %.3f s, max %.3f s"
          % (args.problem, n, args.first, args.first + n - 1, mean, half, sum(steps) / n,
             sum(cycles) / max(len(cycles), 1), max(cycles) if cycles else 0.0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
