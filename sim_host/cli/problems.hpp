#pragma once
// The problems the command line plans with, by name (`--problem NAME`,
// `sextant problems`). An entry knows how to build its model and initial
// belief from the command line's inputs and hands them to the planners; the
// planners themselves are the same for every problem.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pil_options.hpp"
#include "sparse_cli.hpp"
#include "suite_types.hpp"

namespace sextant::cli {

// The inputs a problem may take from the command line.
struct ProblemInput {
  std::string scenario;  // --scenario FILE
  std::string pomdp;     // --pomdp FILE
};

struct Problem {
  std::string_view name;
  std::string_view summary;
  std::string_view inputs;  // which of --scenario / --pomdp it reads, for the listing
  bool closed_loop;         // `sextant run` / `sextant pil` fly it in its own simulated world
  // One planning session (`sextant plan`); returns the exit code. Throws
  // InputError for a bad input file.
  int (*plan)(const ProblemInput& input, const SparseCliOptions& options);
  // `sextant run` on a board whose world is the model (cli/model_run.hpp),
  // for `steps` cycles; nullptr when the problem has its own world (closed_loop).
  int (*run_model)(const ProblemInput& input, const SparseCliOptions& options, int steps) = nullptr;
  // `sextant bench suite`: closed-loop episodes of every planner on the
  // problem's model, one row per planner (suite_runner.hpp); nullptr keeps
  // the problem out of the suite.
  std::vector<SuiteRow> (*suite)(const SuiteOptions& options) = nullptr;
  // `sextant pil` on the application's firmware image, the world being the
  // model on the host (cli/model_pil.hpp); nullptr when no image flies it.
  int (*pil_model)(const ProblemInput& input, const PilOptions& options) = nullptr;
  // `sextant run --profile mcu`: the image's settings in process, the same
  // actions as pil_model for the same seed; nullptr: run takes the planner flags only.
  int (*run_model_mcu)(const ProblemInput& input, const SparseCliOptions& options, int steps) = nullptr;
  // What its planner profile holds (sparse_cli.hpp): `plan`, `run` and
  // `bench suite` refuse more before the problem's functions run.
  ProfileCapacity capacity = capacity_of<Profile>();
};

std::span<const Problem> problems();
// nullptr for a name not in the table.
const Problem* find_problem(std::string_view name);
std::vector<std::string> problem_names();
// The problem a command line names: --problem, or tabular when only --pomdp is given.
const Problem& chosen_problem(const std::string& name, const ProblemInput& input);
// Registers --problem on a command that flies missions (`run`, `pil`).
void add_problem_option(CLI::App& app, std::string& problem);
// The problem a mission command names; UsageError when it has no closed loop
// (for `run`, a model-world loop counts: `model_world_ok`; for `pil`, a
// model-world image: `model_image_ok`).
const Problem& closed_loop_problem(const std::string& name, const char* command, bool model_world_ok = false,
                                   bool model_image_ok = false);

// The entries (one file each).
int plan_beacon(const ProblemInput& input, const SparseCliOptions& options);
int plan_laser_tag(const ProblemInput& input, const SparseCliOptions& options);
int run_laser_tag(const ProblemInput& input, const SparseCliOptions& options, int steps);
std::vector<SuiteRow> suite_laser_tag(const SuiteOptions& options);
int run_laser_tag_mcu(const ProblemInput& input, const SparseCliOptions& options, int steps);
int pil_laser_tag(const ProblemInput& input, const PilOptions& options);
int plan_tabular(const ProblemInput& input, const SparseCliOptions& options);
int plan_tiger(const ProblemInput& input, const SparseCliOptions& options);
int plan_rocksample(const ProblemInput& input, const SparseCliOptions& options);
int plan_rocksample11(const ProblemInput& input, const SparseCliOptions& options);
int plan_rocksample_east(const ProblemInput& input, const SparseCliOptions& options);
int plan_rocksample11_east(const ProblemInput& input, const SparseCliOptions& options);
int plan_rocksample_tours(const ProblemInput& input, const SparseCliOptions& options);
std::vector<SuiteRow> suite_rocksample(const SuiteOptions& options);
int plan_rocksample11_tours(const ProblemInput& input, const SparseCliOptions& options);
int run_tabular(const ProblemInput& input, const SparseCliOptions& options, int steps);
int run_tiger(const ProblemInput& input, const SparseCliOptions& options, int steps);
std::vector<SuiteRow> suite_tiger(const SuiteOptions& options);
int run_tiger_mcu(const ProblemInput& input, const SparseCliOptions& options, int steps);
int pil_tiger(const ProblemInput& input, const PilOptions& options);
int plan_lightdark(const ProblemInput& input, const SparseCliOptions& options);
int run_lightdark(const ProblemInput& input, const SparseCliOptions& options, int steps);
std::vector<SuiteRow> suite_lightdark(const SuiteOptions& options);
int plan_lightdark_policies(const ProblemInput& input, const SparseCliOptions& options);
int run_lightdark_policies(const ProblemInput& input, const SparseCliOptions& options, int steps);
int run_lightdark_mcu(const ProblemInput& input, const SparseCliOptions& options, int steps);
int pil_lightdark(const ProblemInput& input, const PilOptions& options);
int run_rocksample(const ProblemInput& input, const SparseCliOptions& options, int steps);
int run_rocksample11(const ProblemInput& input, const SparseCliOptions& options, int steps);
int run_rocksample_east(const ProblemInput& input, const SparseCliOptions& options, int steps);
int run_rocksample11_east(const ProblemInput& input, const SparseCliOptions& options, int steps);
int run_rocksample_tours(const ProblemInput& input, const SparseCliOptions& options, int steps);
int run_rocksample_tours_mcu(const ProblemInput& input, const SparseCliOptions& options, int steps);
int pil_rocksample_tours(const ProblemInput& input, const PilOptions& options);
int run_rocksample11_tours(const ProblemInput& input, const SparseCliOptions& options, int steps);
int plan_precise_beacon(const ProblemInput& input, const SparseCliOptions& options);
int run_precise_beacon(const ProblemInput& input, const SparseCliOptions& options, int steps);
int run_precise_beacon_mcu(const ProblemInput& input, const SparseCliOptions& options, int steps);
int pil_precise_beacon(const ProblemInput& input, const PilOptions& options);
std::vector<SuiteRow> suite_precise_beacon(const SuiteOptions& options);
int plan_lightdark2d(const ProblemInput& input, const SparseCliOptions& options);
int run_lightdark2d(const ProblemInput& input, const SparseCliOptions& options, int steps);
std::vector<SuiteRow> suite_lightdark2d(const SuiteOptions& options);
int plan_lightdark2d_policies(const ProblemInput& input, const SparseCliOptions& options);
int run_lightdark2d_policies(const ProblemInput& input, const SparseCliOptions& options, int steps);
int run_lightdark2d_mcu(const ProblemInput& input, const SparseCliOptions& options, int steps);
int pil_lightdark2d(const ProblemInput& input, const PilOptions& options);

}  // namespace sextant::cli
