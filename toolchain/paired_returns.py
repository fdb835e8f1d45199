#!/usr/bin/env python3
"""The paired difference of two rows of `sextant bench suite --json`.

Episode e of every row, and of every run with the same --seed, meets the same
world, so the difference of two rows' per-episode returns (the rows' `returns`)
is a paired comparison: its mean with a 95% interval (normal approximation,
1.96 standard errors of the differences) says whether B beats A, far more
tightly than the two rows' own intervals do.

  python3 toolchain/paired_returns.py A.json B.json --problem rocksample --planner full+t
  python3 toolchain/paired_returns.py S.json S.json --problem lightdark --planner qmdp --planner-b adaptive+p
"""
import argparse
import json
import math
import sys


def find_row(path, problem, planner):
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"{path}: cannot read a suite's JSON ({e})")
    rows = [r for r in doc.get("rows", []) if r.get("problem") == problem and r.get("planner") == planner]
    if not rows:
        have = sorted({(r.get("problem"), r.get("planner")) for r in doc.get("rows", [])})
        sys.exit(f"{path}: no row for problem {problem!r}, planner {planner!r}; it has {have}")
    if "returns" not in rows[0]:
        sys.exit(f"{path}: the row has no per-episode returns (a suite older than the `returns` key)")
    return doc, rows[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("a", help="the suite JSON of the reference row")
    parser.add_argument("b", help="the suite JSON of the compared row (may be the same file)")
    parser.add_argument("--problem", required=True)
    parser.add_argument("--planner", required=True, help="the row's planner in A (and in B unless --planner-b)")
    parser.add_argument("--planner-b", help="the row's planner in B")
    args = parser.parse_args()
    doc_a, a = find_row(args.a, args.problem, args.planner)
    doc_b, b = find_row(args.b, args.problem, args.planner_b or args.planner)
    if doc_a.get("seed") != doc_b.get("seed"):
        sys.exit(f"the runs used other seeds ({doc_a.get('seed')} and {doc_b.get('seed')}): their episodes are not paired")
    ra, rb = a["returns"], b["returns"]
    if len(ra) != len(rb) or len(ra) < 2:
        sys.exit(f"the rows hold {len(ra)} and {len(rb)} episodes: pairing needs the same number, at least 2")
    d = [y - x for x, y in zip(ra, rb)]
    n = len(d)
    mean = sum(d) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in d) / (n - 1))
    same = sum(1 for x in d if x == 0.0)
    print(f"{args.problem}: A {a['planner']} {a['mean_return']:.3f} +- {a['ci95']:.3f} (d {a['depth']}, C {a['obs_samples']}, "
          f"N {a['particles']}), B {b['planner']} {b['mean_return']:.3f} +- {b['ci95']:.3f} (d {b['depth']}, "
          f"C {b['obs_samples']}, N {b['particles']})")
    print(f"B - A: {mean:+.3f} +- {1.96 * sd / math.sqrt(n):.3f} (95%, {n} paired episodes, {same} with equal returns)")


if __name__ == "__main__":
    main()
