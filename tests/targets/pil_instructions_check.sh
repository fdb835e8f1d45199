#!/usr/bin/env bash
# The M7 image's instruction counts per planning session (sextant pil on
# mps2-an500 runs qemu with -icount shift=0; docs/benchmarks.md): the JSON
# reports them for every session that planned, every one within the 60
# million instruction budget, with estimates that follow from the counts, and
# two runs of the same mission count the same instructions to the stated
# resolution (the count is instruction-driven, not the host's time). Exits 77
# (ctest: skipped) when the host's sextant is not built.
#   pil_instructions_check.sh SEXTANT IMAGE
sextant=$1
image=$2
source "$(dirname "$0")/lib.sh"
skip_unless_built "$sextant" "host sextant" host-debug
for run in 1 2; do
  "$sextant" pil --target mps2-an500 --firmware "$image" --seed 3 --steps 14 --dropout 0.2 --json >"$scratch/$run.json"
done
python3 - "$scratch/1.json" "$scratch/2.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
ins, again = a["instructions_per_plan"], b["instructions_per_plan"]
planned = a["steps"] - a["holds"]
assert ins["sessions"] == a["plan_time_us"]["sessions"] == planned > 0, (ins, a["plan_time_us"], planned)
assert 0 < ins["median"] <= ins["max"] <= ins["budget"] == 60_000_000, ins
assert ins["max_within_budget"] is True, ins
assert ins["max"] == a["plan_time_us"]["max"] * ins["resolution"], (ins, a["plan_time_us"])
lo, hi = ins["ipc_range"]
for mhz in (400, 600):
    fast, slow = ins["estimate_ms"][f"{mhz}MHz"]["max"]
    assert abs(fast - ins["max"] / (hi * mhz * 1e3)) < 1e-9 and abs(slow - ins["max"] / (lo * mhz * 1e3)) < 1e-9, ins
assert a["actions"] == b["actions"], (a["actions"], b["actions"])
for key in ("median", "max"):
    assert abs(ins[key] - again[key]) <= ins["resolution"], (key, ins[key], again[key])
print(f"ok: {ins['sessions']} sessions, instructions median {ins['median']:.0f}, max {ins['max']:.0f} "
      f"(budget {ins['budget']}); the second run {again['median']:.0f}, {again['max']:.0f}")
PY
