#include "problems.hpp"

#include <array>

#include "cli_common.hpp"
#include "sextant/laser_tag/laser_tag_profile.hpp"
#include "sextant/precise_beacon/precise_beacon_profile.hpp"
#include "sextant/rocksample/rocksample_profile.hpp"

namespace sextant::cli {

namespace {
constexpr ProfileCapacity kRockSample = capacity_of<rocksample::RockSampleProfile>();
constexpr ProfileCapacity kRockSampleTours = capacity_of<rocksample::RockSampleToursProfile>();
}  // namespace

std::span<const Problem> problems() {
  static constexpr std::array<Problem, 15> kTable = {{
      {"beacon", "beacon navigation: localise from beacon readings, avoid obstacles, reach the goal (the default)",
       "--scenario FILE (default: the built-in mission)", true, plan_beacon},
      {"tabular", "a discrete POMDP from a Cassandra .POMDP file, through its generative model",
       "--pomdp FILE (required)", false, plan_tabular, run_tabular},
      {"tiger", "the Tiger problem as a hand-written generative model (apps/tiger): listen or open a door",
       "none (the model is fixed)", false, plan_tiger, run_tiger, suite_tiger, pil_tiger, run_tiger_mcu},
      {"lightdark", "LightDark1D of POMDPModels.jl (apps/lightdark): localise in the light, walk home, declare",
       "none (the model is fixed)", false, plan_lightdark, run_lightdark, suite_lightdark, pil_lightdark,
       run_lightdark_mcu},
      {"lightdark-policies",
       "LightDark1D with frontier policies at the leaves: walks into the light and home the tree may hand over to",
       "none (the model is fixed)", false, plan_lightdark_policies, run_lightdark_policies},
      {"rocksample", "RockSample(7, 8) (apps/rocksample): check rocks from afar, sample the good ones, exit east",
       "none (the standard map)", false, plan_rocksample, run_rocksample, suite_rocksample, nullptr, nullptr,
       kRockSample},
      {"rocksample11", "RockSample(11, 11) (apps/rocksample): the larger standard map", "none (the standard map)",
       false, plan_rocksample11, run_rocksample11, nullptr, nullptr, nullptr, kRockSample},
      {"rocksample-east", "RockSample(7, 8) with always-east's value at the leaves instead of the hindsight value",
       "none (the standard map)", false, plan_rocksample_east, run_rocksample_east, nullptr, nullptr, nullptr,
       kRockSample},
      {"rocksample11-east", "RockSample(11, 11) with always-east's value at the leaves", "none (the standard map)",
       false, plan_rocksample11_east, run_rocksample11_east, nullptr, nullptr, nullptr, kRockSample},
      {"rocksample-tours",
       "RockSample(7, 8) whose leaves may hand over to the best tour through the rocks in any order (the M7 image "
       "and --profile mcu: west to east), checking each at its cell, then the exit",
       "none (the standard map)", false, plan_rocksample_tours, run_rocksample_tours, nullptr, pil_rocksample_tours,
       run_rocksample_tours_mcu, kRockSampleTours},
      {"rocksample11-tours", "RockSample(11, 11) with the west-to-east tours at the leaves", "none (the standard map)",
       false, plan_rocksample11_tours, run_rocksample11_tours, nullptr, nullptr, nullptr, kRockSampleTours},
      {"precise-beacon",
       "precise beacon navigation (apps/precise_beacon): read a short-range beacon, then pass a narrow gap",
       "none (the layout is fixed)", false, plan_precise_beacon, run_precise_beacon, suite_precise_beacon,
       pil_precise_beacon, run_precise_beacon_mcu, capacity_of<precise_beacon::PreciseBeaconProfile>()},
      {"lightdark2d",
       "light-dark in 2-D (apps/lightdark2d): read in a light band, then pass a wall's gap to a goal in the dark",
       "none (the layout is fixed)", false, plan_lightdark2d, run_lightdark2d, suite_lightdark2d},
      {"lightdark2d-policies",
       "light-dark in 2-D with frontier policies at the leaves: walks into the light and through the gap",
       "none (the layout is fixed)", false, plan_lightdark2d_policies, run_lightdark2d_policies, nullptr,
       pil_lightdark2d, run_lightdark2d_mcu},
      {"laser-tag", "Laser Tag (apps/laser_tag): find and tag an opponent that runs away, from eight noisy laser beams",
       "none (the map is fixed)", false, plan_laser_tag, run_laser_tag, suite_laser_tag, pil_laser_tag,
       run_laser_tag_mcu, capacity_of<laser_tag::LaserTagProfile>()},
  }};
  return kTable;
}

const Problem* find_problem(std::string_view name) {
  for (const Problem& p : problems()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::vector<std::string> problem_names() {
  std::vector<std::string> names;
  for (const Problem& p : problems()) names.emplace_back(p.name);
  return names;
}

const Problem& chosen_problem(const std::string& name, const ProblemInput& input) {
  const std::string& chosen =
      name.empty() ? (input.pomdp.empty() ? std::string("beacon") : std::string("tabular")) : name;
  const Problem* p = find_problem(chosen);
  if (p == nullptr) throw UsageError("--problem: expected one of `sextant problems`, got '" + chosen + "'");
  return *p;
}

void add_problem_option(CLI::App& app, std::string& problem) {
  app.add_option("--problem", problem, "the problem (`sextant problems` lists them; default: beacon)")
      ->check(CLI::IsMember(problem_names()));
}

const Problem& closed_loop_problem(const std::string& name, const char* command, bool model_world_ok,
                                   bool model_image_ok) {
  const Problem& p = chosen_problem(name.empty() ? std::string("beacon") : name, ProblemInput{});
  const auto flies = [&](const Problem& q) {
    return q.closed_loop || (model_world_ok && q.run_model != nullptr) || (model_image_ok && q.pil_model != nullptr);
  };
  if (!flies(p)) {
    std::string with;
    for (const Problem& q : problems()) {
      if (flies(q)) with += (with.empty() ? "" : ", ") + std::string(q.name);
    }
    throw UsageError(std::string("--problem: ") + command + " flies a mission; the " + std::string(p.name) +
                     " problem has none (problems with one: " + with + ")");
  }
  return p;
}

}  // namespace sextant::cli
