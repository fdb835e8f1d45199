// `sextant bench kernels`: the deepest level's batch kernels against this
// core's limits, a roofline estimate (docs/benchmarks.md, "The leaf work
// against this CPU's limit").
//
// For each kernel: its measured cost per element (kernel_costs.hpp), its
// operations per element by kind (counted from the source, below), and the
// core's rate for each kind, measured (core_ceilings.hpp). The floor is the
// largest count / rate over the kinds: the time if every kind ran at its
// full rate at once, on its own units, overlapped perfectly, from L1. No
// kernel can beat its floor; the ratio measured / floor says how much a
// rewrite could win at most.
#include <algorithm>
#include <cstdio>
#include <string>

#include "bench_stats.hpp"
#include "cli_common.hpp"
#include "core_ceilings.hpp"
#include "kernel_costs.hpp"
#include "sextant/beacon/host/scenario_file.hpp"

namespace sextant::cli {
namespace {

// Operations per element by kind, in the units of CoreCeilings: 32-bit
// lanes for logic (a 64-bit shift counts 2), element operations elsewhere.
struct ElementOps {
  double f64_add = 0, f64_mul = 0, f64_div = 0, f64_sqrt = 0, u32_logic = 0, u64_mul32 = 0, f64_lookup = 0;
};

// One Philox4x32-10 block (base/random.hpp, sparse/draws.cpp): per round two
// 32 x 32 -> 64-bit products; four 32-bit xors, the two high halves (64-bit
// shifts) and the two low halves put back into 32-bit lanes (64-bit shuffles):
// 4 + 4 + 4 lanes. Ten rounds.
constexpr ElementOps philox_block_ops() {
  ElementOps o;
  o.u64_mul32 = 2 * 10;
  o.u32_logic = 12 * 10;
  return o;
}

// A Gaussian step (sparse::normal_pairs): one block, its two 64-bit words
// assembled (a shift and an or each: 8 lanes), and two rectangle draws
// (ziggurat::rectangle_draw). A draw: the layer (and) and the position
// (shift), 4 lanes; the uniform (a conversion, counted as an add, and a
// multiply); x = u * x[i] (a multiply after a lookup); the test against
// x[i + 1] (a lookup and a compare); the sign bit (and, shift, xor: 6 lanes)
// and the outside flag (2 lanes). The ~1.2% of draws outside their rectangle
// are left out.
constexpr ElementOps gaussian_step_ops() {
  ElementOps o = philox_block_ops();
  o.u32_logic += 8 + 2 * (4 + 6 + 2);
  o.f64_add += 2 * 2;
  o.f64_mul += 2 * 2;
  o.f64_lookup += 2 * 2;
  return o;
}

// A beacon reward (BeaconModel::rewards' kernel) with k obstacles: the goal
// term scale / (|p - goal| + eps) - two differences, two squares, a sum, the
// square root, an add and a division - and per obstacle two differences, two
// squares, a sum, a compare (counted as an add), the select of the penalty
// (a 64-bit and: 2 lanes) and its subtraction.
constexpr ElementOps reward_ops(int obstacles) {
  ElementOps o;
  o.f64_add = 4 + 5.0 * obstacles;
  o.f64_mul = 2 + 2.0 * obstacles;
  o.f64_sqrt = 1;
  o.f64_div = 1;
  o.u32_logic = 2.0 * obstacles;
  return o;
}

// A successor's reward (BeaconModel::successor_rewards): its coordinates
// b + sigma * n (two multiplies, two adds), then the reward.
constexpr ElementOps successor_reward_ops(int obstacles) {
  ElementOps o = reward_ops(obstacles);
  o.f64_add += 2;
  o.f64_mul += 2;
  return o;
}

struct Floor {
  double cycles = 0.0;
  std::string bound;  // the kind that sets it
};

Floor floor_of(const ElementOps& o, const CoreCeilings& c) {
  Floor f;
  const auto consider = [&](double ops, double rate, const char* kind) {
    if (ops > 0.0 && rate > 0.0 && ops / rate > f.cycles) {
      f.cycles = ops / rate;
      f.bound = kind;
    }
  };
  consider(o.f64_add, c.f64_add, "f64 add");
  consider(o.f64_mul, c.f64_mul, "f64 mul");
  consider(o.f64_div, c.f64_div, "f64 div");
  consider(o.f64_sqrt, c.f64_sqrt, "f64 sqrt");
  consider(o.u32_logic, c.u32_logic, "integer logic");
  consider(o.u64_mul32, c.u64_mul32, "32x32->64 multiply");
  consider(o.f64_lookup, c.f64_lookup, "table lookup");
  return f;
}

nlohmann::json ops_json(const ElementOps& o) {
  return {{"f64_add", o.f64_add},     {"f64_mul", o.f64_mul},     {"f64_div", o.f64_div},      {"f64_sqrt", o.f64_sqrt},
          {"u32_logic", o.u32_logic}, {"u64_mul32", o.u64_mul32}, {"f64_lookup", o.f64_lookup}};
}

}  // namespace

int bench_kernels(int argc, char** argv) {
  CLI::App app{"The deepest level's batch kernels against this core's measured limits (a roofline estimate)",
               "sextant bench kernels"};
  int repeats = 7;
  bool json = false;
  app.add_option("--repeats", repeats, "repeats of every measurement; the best counts (default 7)")
      ->check(CLI::Range(1, 1000));
  app.add_flag("--json", json, "print one JSON object on stdout");
  if (auto code = parse_arguments(app, argc, argv)) return *code;
  return run_guarded("sextant bench kernels", [&]() -> int {
    const beacon::host::ScenarioFile sc;
    const beacon::BeaconModel model(sc.scenario.model);
    const int obstacles = static_cast<int>(model.params().obstacles.size());

    std::fprintf(stderr, "Measuring this core's rates and the kernels (about 3 s)...\n");
    const CoreCeilings c = measure_core_ceilings(repeats);
    const KernelCosts k = measure_kernel_costs(model, repeats);
    const bool cycles_known = c.clock_ghz > 0.0;
    const char* unit = cycles_known ? "per cycle" : "per ns";

    std::fprintf(stderr, "\nCPU: %s; clock %.2f GHz (dependent integer adds); kernels' clones: %s\n",
                 cpu_model().c_str(), c.clock_ghz, c.vector_level.c_str());
    std::fprintf(stderr,
                 "Rates, element operations %s: f64 add %.2f, mul %.2f, div %.3f, sqrt %.3f; "
                 "integer logic %.1f (32-bit lanes); 32x32->64 multiply %.2f; table lookup %.2f\n\n",
                 unit, c.f64_add, c.f64_mul, c.f64_div, c.f64_sqrt, c.u32_logic, c.u64_mul32, c.f64_lookup);

    struct Row {
      const char* name;
      double ns;
      ElementOps ops;
    };
    const Row rows[] = {
        {"Philox4x32-10 block (batches of 50)", k.philox_block_batched_ns, philox_block_ops()},
        {"Gaussian step (batches of 50)", k.gaussian_step_batched_ns, gaussian_step_ops()},
        {"beacon reward (batches of 50)", k.beacon_reward_ns, reward_ops(obstacles)},
        {"successor reward (batches of 50)", k.beacon_successor_reward_ns, successor_reward_ops(obstacles)},
    };
    nlohmann::json out_rows = nlohmann::json::array();
    std::fprintf(stderr, "%-38s %9s %9s %9s %10s  %s\n", "kernel (per element)", "ns", "cycles", "floor", "measured/",
                 "floor set by");
    std::fprintf(stderr, "%-38s %9s %9s %9s %10s\n", "", "", "", "(cycles)", "floor");
    for (const Row& r : rows) {
      const Floor f = floor_of(r.ops, c);
      const double cycles = cycles_known ? r.ns * c.clock_ghz : r.ns;
      const double ratio = f.cycles > 0.0 ? cycles / f.cycles : 0.0;
      std::fprintf(stderr, "%-38s %9.2f %9.1f %9.2f %9.1fx  %s\n", r.name, r.ns, cycles, f.cycles, ratio,
                   f.bound.c_str());
      out_rows.push_back({{"kernel", r.name},
                          {"ns", r.ns},
                          {"cycles", cycles},
                          {"floor_cycles", f.cycles},
                          {"measured_over_floor", ratio},
                          {"floor_set_by", f.bound},
                          {"ops_per_element", ops_json(r.ops)}});
    }
    std::fprintf(stderr,
                 "\nOne at a time: Philox block %.2f ns, Gaussian step %.2f ns. The floor assumes every kind of "
                 "operation at its full rate at once, from L1; a kernel cannot beat it.\n",
                 k.philox_block_ns, k.gaussian_step_ns);
    if (!cycles_known) std::fprintf(stderr, "(The clock is not measured on this architecture: \"cycles\" are ns.)\n");
    if (json) {
      print_json({{"bench", "kernels"},
                  {"cpu", cpu_model()},
                  {"clock_ghz", c.clock_ghz},
                  {"vector_level", c.vector_level},
                  {"rates_per_cycle",
                   {{"f64_add", c.f64_add},
                    {"f64_mul", c.f64_mul},
                    {"f64_div", c.f64_div},
                    {"f64_sqrt", c.f64_sqrt},
                    {"u32_logic", c.u32_logic},
                    {"u64_mul32", c.u64_mul32},
                    {"f64_lookup", c.f64_lookup}}},
                  {"one_at_a_time_ns", {{"philox_block", k.philox_block_ns}, {"gaussian_step", k.gaussian_step_ns}}},
                  {"rows", out_rows}});
    }
    return kExitOk;
  });
}

}  // namespace sextant::cli
