# `sextant bench kernels`: the roofline's JSON names the core's rates and,
# for every kernel, its cost, its floor and the kind of operation that sets
# the floor; a bad repeat count is a usage error.
source "$(dirname "$0")/lib.sh"

expect_exit 0 bench kernels --repeats 1 --json
expect_contains "$SCRATCH/err" "floor set by"
[[ "$(json_get 'd["bench"]')" == kernels ]] || fail "bench: $(json_get 'd["bench"]')"
json_get 'all(v > 0 for v in d["rates_per_cycle"].values())' | grep -q True ||
  fail "a rate is not positive: $(json_get 'd["rates_per_cycle"]')"
[[ "$(json_get 'len(d["rows"])')" == 4 ]] || fail "rows: $(json_get 'len(d["rows"])')"
json_get 'all(r["ns"] > 0 and r["floor_cycles"] > 0 and r["measured_over_floor"] > 0 for r in d["rows"])' |
  grep -q True || fail "a kernel without its cost or floor: $(json_get 'd["rows"]')"
# The floors are set by the kinds the op counts say dominate: the Gaussian
# step has lookups, the rewards a square root, a division and many adds.
json_get 'all(r["floor_set_by"] in ("f64 add", "f64 mul", "f64 div", "f64 sqrt", "integer logic",
  "32x32->64 multiply", "table lookup") for r in d["rows"])' | grep -q True || fail "floor_set_by"
json_get '[r["ops_per_element"]["f64_lookup"] for r in d["rows"]] == [0, 4, 0, 0]' | grep -q True ||
  fail "lookups per element: $(json_get '[r["ops_per_element"] for r in d["rows"]]')"
# The clock is measured on x86-64 and aarch64 (the hosts this runs on).
json_get 'd["clock_ghz"] > 0.1' | grep -q True || fail "clock_ghz: $(json_get 'd["clock_ghz"]')"

expect_exit 2 bench kernels --repeats 0
expect_exit 2 bench kernels --bogus
expect_exit 0 bench kernels --help
expect_contains "$SCRATCH/out" "--repeats"
