// `sextant random-pomdp`: a seeded random discrete POMDP on stdout, in
// Cassandra .POMDP format with explicit numbers (docs/cli.md).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "io/random_pomdp.hpp"

namespace sextant::cli {
namespace {

// The text is about 20 bytes per table entry: 2^24 entries is ~350 MB, more
// than any test or benchmark here needs, and an accident beyond that.
constexpr std::uint64_t kMaxWrittenEntries = std::uint64_t{1} << 24;
constexpr int kMaxCliStates = 4096;
constexpr int kMaxCliActions = 1024;
constexpr int kMaxCliObservations = 4096;

int random_pomdp_usage_error(const std::string& message) {
  std::cerr << "sextant random-pomdp: " << message << "\n(run 'sextant random-pomdp --help' for the options)\n";
  return kExitUsage;
}

}  // namespace

int cmd_random_pomdp(int argc, char** argv) {
  CLI::App app{
      "Writes a seeded random POMDP in Cassandra .POMDP format to stdout (explicit numbers; the same\n"
      "arguments give a byte-identical file). Every T(.|s,a) and O(.|s',a) row is uniform on the\n"
      "probability simplex (normalised exponentials), R(s,a) is uniform in [reward-min, reward-max]\n"
      "(default [0, 1]), the start belief is uniform. The header comment repeats the arguments.",
      "sextant random-pomdp"};
  io::RandomPomdpSpec spec;
  app.add_option("--states", spec.states, "number of states, in [1, " + std::to_string(kMaxCliStates) + "]")
      ->required()
      ->check(CLI::Range(1, kMaxCliStates));
  app.add_option("--actions", spec.actions, "number of actions, in [1, " + std::to_string(kMaxCliActions) + "]")
      ->required()
      ->check(CLI::Range(1, kMaxCliActions));
  app.add_option("--observations", spec.observations,
                 "number of observations, in [1, " + std::to_string(kMaxCliObservations) + "]")
      ->required()
      ->check(CLI::Range(1, kMaxCliObservations));
  app.add_option("--seed", spec.seed, "random seed, an integer in [0, 2^64 - 1]")->required()->check(seed_value());
  app.add_option("--discount", spec.discount, "discount factor, in (0, 1]")->capture_default_str();
  app.add_option("--reward-min", spec.reward_min, "smallest reward, in [-1e12, 1e12]")->capture_default_str();
  app.add_option("--reward-max", spec.reward_max, "largest reward, in [reward-min, 1e12]")->capture_default_str();
  app.footer("The tables may hold at most 2^24 entries: A*S*S + A*S*Z + S*A <= 16777216.");
  if (const auto code = parse_arguments(app, argc, argv)) return *code;

  if (!(spec.discount > 0.0 && spec.discount <= 1.0)) {
    return random_pomdp_usage_error("--discount: expected a number in (0, 1], got " + shortest_text(spec.discount));
  }
  if (!(std::fabs(spec.reward_min) <= io::kMaxRandomReward)) {
    return random_pomdp_usage_error("--reward-min: expected a number in [-1e12, 1e12], got " +
                                    shortest_text(spec.reward_min));
  }
  if (!(std::fabs(spec.reward_max) <= io::kMaxRandomReward)) {
    return random_pomdp_usage_error("--reward-max: expected a number in [-1e12, 1e12], got " +
                                    shortest_text(spec.reward_max));
  }
  if (!(spec.reward_min <= spec.reward_max)) {
    return random_pomdp_usage_error("--reward-max: expected a number >= --reward-min (" +
                                    shortest_text(spec.reward_min) + "), got " + shortest_text(spec.reward_max));
  }
  const auto S = static_cast<std::uint64_t>(spec.states), A = static_cast<std::uint64_t>(spec.actions),
             Z = static_cast<std::uint64_t>(spec.observations);
  const std::uint64_t entries = A * S * S + A * S * Z + S * A;
  if (entries > kMaxWrittenEntries) {
    return random_pomdp_usage_error(
        "--states/--actions/--observations: expected at most 2^24 = " + std::to_string(kMaxWrittenEntries) +
        " table entries (A*S*S + A*S*Z + S*A), got " + std::to_string(entries));
  }

  return run_guarded("random-pomdp", [&] {
    const io::PomdpTables tables = io::make_random_pomdp(spec);
    std::ostringstream header;
    header << "sextant random-pomdp --states " << spec.states << " --actions " << spec.actions << " --observations "
           << spec.observations << " --seed " << spec.seed << " --discount " << shortest_text(spec.discount)
           << " --reward-min " << shortest_text(spec.reward_min) << " --reward-max " << shortest_text(spec.reward_max)
           << "\n"
           << "T(.|s,a) and O(.|s',a): each row uniform on the probability simplex (normalised exponentials)\n"
           << "R(s,a): uniform in [" << shortest_text(spec.reward_min) << ", " << shortest_text(spec.reward_max)
           << "]; start: uniform; indices are 0-based";
    const std::string text = io::write_cassandra_pomdp(tables, header.str());
    std::fwrite(text.data(), 1, text.size(), stdout);
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) throw std::runtime_error("cannot write to stdout");
    return int{kExitOk};
  });
}

}  // namespace sextant::cli
