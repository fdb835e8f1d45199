// The deadline of the particle-belief planners: it ends a session with the
// outcome "deadline", soon after it expires, and only truncates the session
// (what was finished is what an undisturbed run computes).
//
// Time here is the model's own work: every transition it applies advances a
// counter, and the deadline expires when the counter reaches a limit. So the
// tests measure how much work a planner does past its deadline, the same on
// every machine and target, instead of timing anything.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "same_value.hpp"
#include "sextant/base/deadline.hpp"
#include "sextant/base/random.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"

using namespace sextant;
using namespace sextant::sparse;

namespace {

// A 4-state ring: an action moves by a + (0, 1 or 2) steps; the state is seen
// right with probability 0.7, otherwise as its successor. The reward depends
// on the action, so every level of the tree can be switched.
struct RingModel {
  using State = int;
  using Observation = int;
  using Noise = double;

  std::uint64_t* work = nullptr;  // transitions applied so far: the tests' clock

  Noise draw_noise(const RandomStream& stream, std::uint32_t index) const { return stream.uniform(index); }
  State apply(State x, int a, Noise u) const {
    ++*work;
    return (x + a + static_cast<int>(u * 3.0)) % 4;
  }
  State step(State x, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(x, a, draw_noise(stream, index));
  }
  Observation sample_observation(State x, int, const RandomStream& stream, std::uint32_t index) const {
    return stream.uniform(index) < 0.7 ? x : (x + 1) % 4;
  }
  double log_observation(Observation z, State x, int) const {
    if (z == x) return std::log(0.7);
    return z == (x + 1) % 4 ? std::log(0.3) : -std::numeric_limits<double>::infinity();
  }
  double reward(State x, int a) const { return x == 2 * a ? 1.0 : 0.1 * x; }
  int num_actions() const { return 2; }
  double discount() const { return 0.95; }
  bool state_only_reward() const { return false; }
  double max_abs_reward() const { return 1.0; }
};

// Depth 4 (where a depth-1 subtree is large) with a tree small enough for
// every target: (|A| C)^4 = 20,736 leaves.
struct RingProfile {
  static constexpr int kMaxDepth = 4;
  static constexpr int kMaxActions = 2;
  static constexpr int kMaxObsSamples = 6;
  static constexpr std::size_t kMaxParticles = 6;
  static constexpr int kMaxStoredDepth = 4;
  static constexpr std::size_t kMaxPoolNodes = 1 + 12 + 144 + 1728;
  static constexpr int kMaxIterations = 400;
  static constexpr const char* kName = "ring";
};

// Expires once the model has applied `limit` transitions.
class WorkDeadline final : public Deadline {
 public:
  WorkDeadline(const std::uint64_t& work, std::uint64_t limit) : work_(&work), limit_(limit) {}
  bool expired() const override { return *work_ >= limit_; }

 private:
  const std::uint64_t* work_;
  std::uint64_t limit_;
};

using Full = FullSparsePlanner<RingModel, RingProfile>;
using Adaptive = AdaptiveSparsePlanner<RingModel, RingProfile>;

// Static: the adaptive planner's pool is too large for a small target's stack.
Full g_full;
Adaptive g_adaptive;

struct Fixture {
  std::uint64_t work = 0;
  RingModel model{&work};
  ParticleBelief<int, RingProfile::kMaxParticles> root;
  SparseParams params;

  Fixture() {
    root.set_size(6);
    for (std::size_t i = 0; i < 6; ++i) {
      root.state(i) = static_cast<int>(i % 4);
      root.set_log_weight(i, 0.0);
    }
    REQUIRE(root.normalise() == Status::ok);
    params.depth = 4;
    params.obs_samples = 6;
    params.particles = 6;
    params.seed = 5;
    params.max_iterations = 300;
  }
};

// The work counter at the end of every iteration of an adaptive session.
struct WorkLog final : IterationObserver {
  const std::uint64_t* work = nullptr;
  std::uint64_t at[RingProfile::kMaxIterations + 1] = {};
  int count = 0;
  void on_iteration(const IterationReport& report) override {
    at[report.iteration] = *work;
    count = report.iteration + 1;
  }
};

using test::same;

// The planners read the deadline while plan() runs, through a pointer their
// engine holds for the session: a temporary deadline must not bind (a caller
// that wants none calls the overload without one), and neither may a
// temporary reach the engine directly.
template <class Planner>
constexpr bool takes_temporary_deadline = requires(Planner& p, const RingModel& m,
                                                   const ParticleBelief<int, RingProfile::kMaxParticles>& b,
                                                   const SparseParams& s) {
  p.plan(m, b, s, NoDeadline{});
};
template <class Planner>
constexpr bool takes_named_deadline = requires(Planner& p, const RingModel& m,
                                               const ParticleBelief<int, RingProfile::kMaxParticles>& b,
                                               const SparseParams& s, const NoDeadline& d) {
  p.plan(m, b, s, d);
};
template <class Planner>
constexpr bool runs_without_deadline = requires(Planner& p, const RingModel& m,
                                                const ParticleBelief<int, RingProfile::kMaxParticles>& b,
                                                const SparseParams& s) {
  p.plan(m, b, s);
};
static_assert(!takes_temporary_deadline<Full> && !takes_temporary_deadline<Adaptive>,
              "a temporary deadline would be read after it is gone");
static_assert(takes_named_deadline<Full> && takes_named_deadline<Adaptive>);
static_assert(runs_without_deadline<Full> && runs_without_deadline<Adaptive>);
template <class Engine>
constexpr bool engine_takes_temporary_deadline = requires(Engine& e, const RingModel& m, const SparseParams& s) {
  e.begin(m, s, NoDeadline{});
};
static_assert(!engine_takes_temporary_deadline<SparseEngine<RingModel, RingProfile>>,
              "the engine keeps the deadline for the session: a temporary must not bind");

// One session under a deadline at `limit` transitions: it must end by the
// deadline, at most `allowed` transitions late.
template <class Planner>
typename Planner::Result plan_until(Planner& planner, Fixture& f, std::uint64_t limit, std::uint64_t allowed) {
  f.work = 0;
  const WorkDeadline deadline(f.work, limit);
  const typename Planner::Result r = planner.plan(f.model, f.root, f.params, deadline);
  CHECK(r.outcome == Outcome::deadline);
  CHECK(r.status == Status::deadline_reached);
  CHECK(f.work >= limit);
  CHECK(f.work - limit <= allowed);
  return r;
}

}  // namespace

TEST_CASE("the full planner stops within one depth-(d-2) subtree of its deadline") {
  Fixture f;
  const Full::Result undisturbed = g_full.plan(f.model, f.root, f.params);
  REQUIRE(undisturbed.outcome == Outcome::complete);
  const std::uint64_t total = f.work;
  // Between two polls runs at most one depth-2 posterior's subtree: 1/144 of
  // the tree here. A poll at depth 1 only would let 1/12 of it run past.
  const std::uint64_t allowed = total / 50;
  for (const double share : {0.05, 0.3, 0.55, 0.9}) {
    CAPTURE(share);
    const auto limit = static_cast<std::uint64_t>(share * static_cast<double>(total));
    const Full::Result r = plan_until(g_full, f, limit, allowed);
    CHECK_FALSE(r.bounds_valid);
  }
}

TEST_CASE("the adaptive planner's deadline: in iteration 0 and inside a refinement switch") {
  Fixture f;
  WorkLog log;
  log.work = &f.work;
  const NoDeadline none;
  const Adaptive::Result undisturbed = g_adaptive.plan(f.model, f.root, f.params, none, &log);
  REQUIRE(log.count >= 3);
  REQUIRE(undisturbed.iterations >= 2);
  const std::uint64_t iteration0 = log.at[0];
  const std::uint64_t allowed = iteration0 / 20;

  SUBCASE("in iteration 0 the session ends without bounds") {
    const Adaptive::Result r = plan_until(g_adaptive, f, iteration0 / 2, allowed);
    CHECK_FALSE(r.bounds_valid);
  }

  SUBCASE("inside a switch the session ends with the bounds of the last committed switch") {
    // The most expensive refinement iteration: the old poll (between
    // iterations only) would have let all of it run past the deadline.
    int widest = 1;
    for (int i = 1; i < log.count; ++i) {
      if (log.at[i] - log.at[i - 1] > log.at[widest] - log.at[widest - 1]) widest = i;
    }
    REQUIRE(log.at[widest] - log.at[widest - 1] > 4 * allowed);
    const std::uint64_t limit = log.at[widest - 1] + (log.at[widest] - log.at[widest - 1]) / 2;
    const Adaptive::Result r = plan_until(g_adaptive, f, limit, allowed);
    CHECK(r.bounds_valid);
    // The deadline only truncated the session: every iteration it recorded
    // holds the undisturbed run's bounds, up to the one it cut short, and the
    // result is the last record.
    const auto records = g_adaptive.iterations();
    REQUIRE(records.size() >= static_cast<std::size_t>(widest));
    REQUIRE(records.size() <= static_cast<std::size_t>(widest) + 1);
    CHECK(r.iterations + 1 == static_cast<int>(records.size()));
    for (int a = 0; a < r.num_actions; ++a) {
      CHECK(same(r.ub[a], records.back().ub[a]));
      CHECK(same(r.lb[a], records.back().lb[a]));
      CHECK(r.lb[a] <= r.ub[a]);
    }
  }
}

TEST_CASE("an adaptive session truncated by its deadline computed what the undisturbed one did") {
  Fixture f;
  const Adaptive::Result undisturbed = g_adaptive.plan(f.model, f.root, f.params);
  static Adaptive::Record expected[RingProfile::kMaxIterations + 1];  // static: off the stack
  const auto full_records = g_adaptive.iterations();
  for (std::size_t i = 0; i < full_records.size(); ++i) expected[i] = full_records[i];
  const std::uint64_t total = f.work;
  REQUIRE(undisturbed.iterations >= 2);
  for (const double share : {0.6, 0.8, 0.95}) {
    CAPTURE(share);
    f.work = 0;
    const WorkDeadline deadline(f.work, static_cast<std::uint64_t>(share * static_cast<double>(total)));
    (void)g_adaptive.plan(f.model, f.root, f.params, deadline);
    const auto records = g_adaptive.iterations();
    REQUIRE(records.size() <= full_records.size());
    // All but the last record are whole iterations of the undisturbed run.
    for (std::size_t i = 0; i + 1 < records.size(); ++i) {
      CAPTURE(i);
      CHECK(records[i].original_nodes == expected[i].original_nodes);
      for (int a = 0; a < undisturbed.num_actions; ++a) {
        CHECK(same(records[i].ub[a], expected[i].ub[a]));
        CHECK(same(records[i].lb[a], expected[i].lb[a]));
      }
    }
  }
}
