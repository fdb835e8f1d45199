// `sextant problems`: the problems `plan`, `run` and `pil` know, one line
// each (docs/cli.md); --json prints them as an array of {name, summary, ...}.
#include <cstdio>

#include "cli_common.hpp"
#include "problems.hpp"

namespace sextant::cli {

int cmd_problems(int argc, char** argv) {
  CLI::App app{"The problems that plan, run and pil take with --problem NAME", "sextant problems"};
  bool json = false;
  app.add_flag("--json", json, "print one JSON object on stdout: {\"problems\": [{name, summary, ...}]}");
  if (auto code = parse_arguments(app, argc, argv)) return *code;
  if (json) {
    nlohmann::json list = nlohmann::json::array();
    for (const Problem& p : problems()) {
      nlohmann::json commands = {"plan"};
      if (p.closed_loop || p.run_model != nullptr) commands.push_back("run");
      if (p.closed_loop || p.pil_model != nullptr) commands.push_back("pil");
      list.push_back({{"name", p.name},
                      {"summary", p.summary},
                      {"inputs", p.inputs},
                      {"commands", commands},
                      {"profile", p.capacity.profile},
                      {"max_obs_samples", p.capacity.obs_samples},
                      {"max_particles", p.capacity.particles}});
    }
    print_json({{"problems", list}});
    return kExitOk;
  }
  for (const Problem& p : problems()) {
    std::printf(
        "%-10s %s\n%-10s   input: %s; commands: plan%s\n%-10s   planner profile %s: --obs-samples <= %d, "
        "--particles <= %d\n",
        std::string(p.name).c_str(), std::string(p.summary).c_str(), "", std::string(p.inputs).c_str(),
        p.closed_loop || p.pil_model != nullptr ? ", run, pil" : (p.run_model != nullptr ? ", run" : ""), "",
        std::string(p.capacity.profile).c_str(), p.capacity.obs_samples, p.capacity.particles);
  }
  return kExitOk;
}

}  // namespace sextant::cli
