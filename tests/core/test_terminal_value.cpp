// A model's terminal value h (model/knowledge.hpp) at the tree's deepest
// level: the leaf value becomes max_a r(b, a) + gamma E_b[h]. A constant h
// shifts every root value by gamma^(d+1) h; a state-dependent h keeps the
// adaptive planner at tau_Z equal to the full planner number for number on
// both the state-only and the action-dependent reward paths, and refining
// from tau_O to tau_Z ends at the full planner's numbers. The predictive
// leaf's pass also gathers the extremes of R and h the focused planner's
// cheap bound needs.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <memory>

#include "same_value.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/model/knowledge.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_mcu.hpp"
#include "sextant/sparse/sparse_engine.hpp"
#include "sparse_params.hpp"

using namespace sextant;
using namespace sextant::sparse;
using beacon::BeaconModel;
using beacon::Point2;

namespace {

// The beacon model with a terminal value, and optionally an action-dependent
// reward (so that the planners take their general path).
struct WithTerminal {
  using State = BeaconModel::State;
  using Observation = BeaconModel::Observation;
  using Noise = BeaconModel::Noise;

  const BeaconModel* base = nullptr;
  bool constant = true;
  double c = 0.0;
  bool action_reward = false;

  int num_actions() const { return base->num_actions(); }
  double discount() const { return base->discount(); }
  bool state_only_reward() const { return !action_reward; }
  double max_abs_reward() const { return base->max_abs_reward() + 1.0; }
  Noise draw_noise(const RandomStream& s, std::uint32_t i) const { return base->draw_noise(s, i); }
  void draw_noises(const RandomStream& s, std::size_t n, Noise* out) const { base->draw_noises(s, n, out); }
  State apply(const State& x, int a, const Noise& n) const { return base->apply(x, a, n); }
  State step(const State& x, int a, const RandomStream& s, std::uint32_t i) const { return base->step(x, a, s, i); }
  Observation sample_observation(const State& x, int a, const RandomStream& s, std::uint32_t i) const {
    return base->sample_observation(x, a, s, i);
  }
  double log_observation(const Observation& z, const State& x, int a) const { return base->log_observation(z, x, a); }
  double reward(const State& x, int a) const { return base->reward(x, a) + (action_reward ? 0.25 * a : 0.0); }
  // h: a constant, or minus ten times the distance to the goal.
  double terminal_value(const State& x) const {
    if (constant) return c;
    const Point2 g = base->params().goal;
    return -10.0 * std::sqrt((x.x - g.x) * (x.x - g.x) + (x.y - g.y) * (x.y - g.y));
  }
};
static_assert(model::GenerativeModel<WithTerminal>);
static_assert(model::HasTerminalValue<WithTerminal>);

// The MCU profile holds these small trees (depth <= 3, C = 5, N = 12), so the
// test runs unchanged on the microcontroller, whose heap cannot hold the
// default profile's pool.
using Profile = McuProfile;
template <typename M>
using Full = FullSparsePlanner<M, Profile>;
template <typename M>
using Adaptive = AdaptiveSparsePlanner<M, Profile>;

struct Fixture {
  beacon::Scenario mission = beacon::default_scenario();
  BeaconModel model{mission.model};
  ParticleBelief<Point2, Profile::kMaxParticles> root;
  Fixture() { REQUIRE(beacon::sample_initial_belief(mission, 12, 5, root) == Status::ok); }
};

using test::same;

SparseParams params(int depth, std::uint64_t seed) { return test::sparse_params(depth, 5, 12, seed); }

}  // namespace

TEST_CASE("a constant terminal value shifts every root value by gamma^(d+1) h") {
  Fixture f;
  for (const bool action_reward : {false, true}) {
    for (int depth = 1; depth <= 3; ++depth) {
      CAPTURE(action_reward);
      CAPTURE(depth);
      const WithTerminal without{&f.model, true, 0.0, action_reward};
      const WithTerminal with{&f.model, true, 7.5, action_reward};
      const double shift = std::pow(without.discount(), depth + 1) * 7.5;
      SparseParams p = params(depth, 40 + static_cast<std::uint64_t>(depth));
      auto full = std::make_unique<Full<WithTerminal>>();
      const auto q0 = full->plan(without, f.root, p);
      const auto q1 = full->plan(with, f.root, p);
      auto adaptive = std::make_unique<Adaptive<WithTerminal>>();
      p.max_iterations = 0;  // the initial topology's bounds
      const auto b0 = adaptive->plan(without, f.root, p);
      const auto b1 = adaptive->plan(with, f.root, p);
      for (int a = 0; a < q0.num_actions; ++a) {
        CHECK(q1.q[a] == doctest::Approx(q0.q[a] + shift).epsilon(1e-12));
        CHECK(b1.ub[a] == doctest::Approx(b0.ub[a] + shift).epsilon(1e-12));
        CHECK(b1.lb[a] == doctest::Approx(b0.lb[a] + shift).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("with a state-dependent terminal value, adaptive at tau_Z equals full, and refinement ends there") {
  Fixture f;
  for (const bool action_reward : {false, true}) {
    for (const bool leaf_expectation : {false, true}) {
      CAPTURE(action_reward);
      CAPTURE(leaf_expectation);
      const WithTerminal m{&f.model, false, 0.0, action_reward};
      SparseParams p = params(2, 9);
      p.leaf_expectation = leaf_expectation;
      auto full = std::make_unique<Full<WithTerminal>>();
      const auto q = full->plan(m, f.root, p);
      REQUIRE(q.status == Status::ok);
      auto adaptive = std::make_unique<Adaptive<WithTerminal>>();
      p.initial_original_fraction = 1.0;
      const auto at_z = adaptive->plan(m, f.root, p);
      for (int a = 0; a < q.num_actions; ++a) {
        CHECK(same(at_z.ub[a], q.q[a]));
        CHECK(same(at_z.lb[a], q.q[a]));
      }
      // From tau_O, refined until nothing is left to switch: the full numbers.
      // (With a state-only reward the deepest level is never switched, and
      // its sampled value differs from the original children's: only equal
      // in expectation, docs/algorithm.md section 5.)
      if (!action_reward) continue;
      p.initial_original_fraction = 0.0;
      p.stop_at_separation = false;
      p.max_iterations = Profile::kMaxIterations;
      p.switch_per_iteration = 4;
      const auto refined = adaptive->plan(m, f.root, p);
      for (int a = 0; a < q.num_actions; ++a) {
        CAPTURE(a);
        CHECK(refined.ub[a] == doctest::Approx(q.q[a]).epsilon(1e-9));
        CHECK(refined.lb[a] == doctest::Approx(q.q[a]).epsilon(1e-9));
      }
    }
  }
}

TEST_CASE("a terminal value that favours the goal changes the root's values") {
  Fixture f;
  const WithTerminal flat{&f.model, true, 0.0, false};
  const WithTerminal towards_goal{&f.model, false, 0.0, false};
  auto full = std::make_unique<Full<WithTerminal>>();
  const SparseParams p = params(1, 3);
  const auto q0 = full->plan(flat, f.root, p);
  const auto q1 = full->plan(towards_goal, f.root, p);
  // h is negative everywhere away from the goal: every value drops.
  for (int a = 0; a < q0.num_actions; ++a) CHECK(q1.q[a] < q0.q[a]);
}

// The focused planner's deepest nodes read their cheap bound's extremes off
// the predictive leaf's pass (SparseEngine::predictive_leaf_and_extremes): the
// same leaf as predictive_leaf, and the least and greatest R(x, b) and h(x)
// over every propagated particle, as a pass of their own finds them.
TEST_CASE("the predictive leaf's extremes are those of the rewards and the terminal value") {
  Fixture f;
  const WithTerminal m{&f.model, false, 0.0, true};
  auto engine = std::make_unique<SparseEngine<WithTerminal, Profile>>();
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const NoDeadline none;
    const SparseEngine<WithTerminal, Profile>::Session session(*engine);
    REQUIRE(engine->begin(m, params(1, seed), none));
    engine->set_root(f.root);
    engine->prepare(0, kSparseRootKey);
    for (int a = 0; a < m.num_actions(); ++a) {
      CAPTURE(seed);
      CAPTURE(a);
      engine->propagate_all(0, a);
      PropagatedExtremes<Profile::kMaxActions> x;
      const LeafValue fused = engine->predictive_leaf_and_extremes(0, x);
      const LeafValue alone = engine->predictive_leaf(0);
      CHECK(same(fused.max, alone.max));
      CHECK(same(fused.min, alone.min));
      const auto& level = engine->level(0);
      REQUIRE(level.prop_size > 1);
      double greatest = -1e300, h_least = 1e300, h_greatest = -1e300;
      for (int b = 0; b < m.num_actions(); ++b) {
        double least = 1e300;
        for (std::size_t i = 0; i < level.prop_size; ++i) {
          least = std::fmin(least, m.reward(level.prop[i], b));
          greatest = std::fmax(greatest, m.reward(level.prop[i], b));
        }
        CHECK(x.least[b] == least);
      }
      for (std::size_t i = 0; i < level.prop_size; ++i) {
        h_least = std::fmin(h_least, m.terminal_value(level.prop[i]));
        h_greatest = std::fmax(h_greatest, m.terminal_value(level.prop[i]));
      }
      CHECK(x.greatest == greatest);
      CHECK(x.h_least == h_least);
      CHECK(x.h_greatest == h_greatest);
      CHECK(h_least < h_greatest);  // the particles differ: the check is not of one value
    }
  }
}
