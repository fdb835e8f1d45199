// A program outside Sextant that plans with it: the corridor door model
// (model/corridor_model.hpp) checked by the conformance kit, one decision
// planned with the adaptive and the full sparse-sampling planners, and a
// closed loop of K steps on Sextant's mission loop and a board whose world is
// the model. The same source is built for the host and as a
// bare-metal Cortex-M7 image (no heap, no exceptions); both print the same
// lines. Exit status: 0 when every step worked, 1 when the model fails the
// conformance kit, 2 when a planner returns an error.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "console.hpp"
#include "corridor_model.hpp"
#include "sextant/base/panic.hpp"
#include "sextant/base/random.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/firmware/model_adapter.hpp"
#include "sextant/firmware/model_world.hpp"
#include "sextant/model/conformance.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"

using consumer::Line;
using corridor::CorridorModel;

namespace {

// The planners' capacities for this problem: depth 3, C = 8 observation
// samples, N = 16 particles, and the tree stored down to depth 2
// (1 + 3 * 8 + 3 * 8 * 3 * 8 = 601 posterior nodes), so every propagated
// node above the deepest level can be refined.
struct CorridorProfile {
  static constexpr int kMaxDepth = 3;
  static constexpr int kMaxActions = corridor::kNumActions;
  static constexpr int kMaxObsSamples = 8;
  static constexpr std::size_t kMaxParticles = 16;
  static constexpr int kMaxStoredDepth = 2;
  static constexpr std::size_t kMaxPoolNodes = 640;
  static constexpr int kMaxIterations = 200;
  static constexpr const char* kName = "corridor";
};
static_assert(sextant::sparse::fits_sparse_engine<CorridorProfile>());

using Adaptive = sextant::sparse::AdaptiveSparsePlanner<CorridorModel, CorridorProfile>;
using Full = sextant::sparse::FullSparsePlanner<CorridorModel, CorridorProfile>;
using Belief = sextant::sparse::ParticleBelief<int, CorridorProfile::kMaxParticles>;

// The planners' workspaces are large and fixed: static storage, never the
// stack or a heap.
Adaptive g_adaptive;
Full g_full;

constexpr int kLoopSteps = 12;
constexpr std::uint64_t kWorldSeed = 2024;
constexpr std::uint64_t kFilterSeed = 77;

sextant::sparse::SparseParams plan_params(std::uint64_t seed) {
  sextant::sparse::SparseParams p;
  p.depth = 3;
  p.obs_samples = 8;
  p.particles = 16;
  p.seed = seed;
  return p;
}

// b0: the robot knows it is in the left half of the corridor (cells 0 .. 3),
// N particles spread evenly over those cells.
void initial_belief(Belief& b) {
  const std::size_t n = CorridorProfile::kMaxParticles;
  b.set_size(n);
  for (std::size_t i = 0; i < n; ++i) {
    b.state(i) = static_cast<int>(i % 4);
    b.set_log_weight(i, 0.0);
  }
  (void)b.normalise();
}

double probability_at_door(const Belief& b) {
  double p = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.state(i) == corridor::kDoorCell) p += b.weight(i);
  }
  return p;
}

// A plan the robot can act on: complete, or stopped by the iteration budget
// before the bounds separated (then the action is the best so far, not a
// certified one). Anything else is an error.
bool usable(sextant::Status s) { return s == sextant::Status::ok || s == sextant::Status::budget_exhausted; }

template <typename Result>
void print_bounds(Line& line, const Result& r) {
  for (int a = 0; a < r.num_actions; ++a) {
    line.text(" ").text(corridor::action_name(a)).text(" [").fixed(r.lb[a]).text(", ").fixed(r.ub[a]).text("]");
  }
}

void on_panic(const char* message, const char* file, int line) {
  Line().text("panic: ").text(message).text(" at ").text(file).text(":").integer(line).end();
  std::_Exit(70);
}

// (1) The conformance kit on every state of the model.
bool check_model(const CorridorModel& model) {
  int states[corridor::kCells];
  for (int i = 0; i < corridor::kCells; ++i) states[i] = i;
  const sextant::model::ConformanceReport r = sextant::model::check_conformance(model, std::span<const int>(states));
  Line line;
  line.text("conformance: ").text(r.message).text(" (").integer(static_cast<long long>(r.comparisons));
  line.text(" comparisons)").end();
  return r.ok();
}

// (2) One decision from b0 with both planners.
bool plan_once(const CorridorModel& model, const Belief& b0) {
  const sextant::sparse::SparseParams p = plan_params(1);
  const Adaptive::Result adaptive = g_adaptive.plan(model, b0, p);
  const Full::Result full = g_full.plan(model, b0, p);
  if (!usable(adaptive.status) || !usable(full.status)) {
    Line().text("plan: adaptive ").text(to_string(adaptive.status)).text(", full ").text(to_string(full.status)).end();
    return false;
  }
  Line line;
  line.text("adaptive: action ").text(corridor::action_name(adaptive.action)).text(", certified ");
  line.yes_no(adaptive.certified).text(" (").text(sextant::sparse::to_string(adaptive.outcome)).text("), iterations ");
  line.integer(adaptive.iterations).text(", bounds");
  print_bounds(line, adaptive);
  line.end();
  line.text("full: action ").text(corridor::action_name(full.action)).text(", q");
  for (int a = 0; a < full.num_actions; ++a) line.text(" ").text(corridor::action_name(a)).text(" ").fixed(full.q[a]);
  line.end();
  line.text("planners agree: ").yes_no(adaptive.action == full.action).end();
  return true;
}

// (3) The closed loop, with Sextant's own pieces: the firmware's mission
// loop (filter, plan, act, report: the code a firmware image runs), the plain
// model adapter (the reading is the model's observation), and a board whose
// world is the model itself (the truth moves by the model's transition, the
// sensor reads its observation, the reward is its reward). None of them was
// written for this model.
struct LeftHalf {
  // b0 as the adapter draws it: particle i in one of cells 0 .. 3.
  int operator()(const sextant::RandomStream&, std::uint32_t i) const { return static_cast<int>(i % 4); }
};
using Adapter = sextant::firmware::ModelAdapter<CorridorModel, LeftHalf>;
using Loop = sextant::firmware::MissionLoop<Adapter, Adaptive, CorridorProfile::kMaxParticles>;
using World = sextant::firmware::ModelWorldBoard<CorridorModel>;

bool closed_loop(const CorridorModel& model) {
  static Adapter adapter(model, LeftHalf{});
  static World world(model, /*truth=*/1, kWorldSeed);
  sextant::firmware::MissionConfig config;
  config.planner = plan_params(0);  // the loop reseeds each cycle from the mission's seed
  config.filter_particles = static_cast<int>(CorridorProfile::kMaxParticles);
  static Loop loop(adapter, config, g_adaptive, world.hal());
  if (loop.start(kFilterSeed) != sextant::Status::ok) {
    Line().text("closed loop: the mission loop refused its settings").end();
    return false;
  }
  double total = 0.0;
  for (int t = 0; t < kLoopSteps; ++t) {
    const int cell = world.truth();
    const sextant::firmware::CycleReport r = loop.cycle();
    if (!r.planned || !usable(r.plan_status)) {
      Line().text("step ").integer(t).text(": no plan (").text(to_string(r.plan_status)).text(")").end();
      return false;
    }
    const World::WorldStep w = world.advance();
    total += w.reward;
    Line line;
    line.text("step ").integer(t).text(": cell ").integer(cell).text(", action ").text(corridor::action_name(w.action));
    line.text(loop.last_plan().certified ? " (certified)" : " (not certified)").text(", reward ").fixed(w.reward);
    line.text(", P(door) ").fixed(probability_at_door(loop.belief())).end();
  }
  Line().text("total reward: ").fixed(total).text(" over ").integer(kLoopSteps).text(" steps").end();
  return true;
}

}  // namespace

int main() {
  sextant::set_panic_handler(on_panic);
  const CorridorModel model;
  if (!check_model(model)) return 1;
  Belief belief;
  initial_belief(belief);
  if (!plan_once(model, belief)) return 2;
  if (!closed_loop(model)) return 2;
  return 0;
}
