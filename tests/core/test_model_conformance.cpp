// The conformance kit (sextant/model/conformance.hpp): every shipped core
// model passes it, and a model broken in one way fails the check for that
// way, with the place of the first failure in the report. (The application
// models are checked in tests/apps.)
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <string>

#include "alloc_guard.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/model/conformance.hpp"
#include "sextant/pomdp/tabular_generative.hpp"
#include "test_models.hpp"

using namespace sextant;
using model::Conformance;
using model::ConformanceReport;

namespace {

// A tabular model with its tables in static storage (up to 6 states,
// 3 actions, 6 observations).
constexpr int kS = 6, kA = 3, kZ = 6;
struct Tables {
  TabularPomdpArrays<kS, kA, kZ> storage;
  AliasEntry alias[kA * kS * kS + kA * kS * kZ];
  double log_obs[kA * kS * kZ];
  std::uint32_t scratch_i[kS];
  double scratch_v[kS];

  template <class Model>
  void build(Model& m) {
    REQUIRE(m.build(storage.view(), alias, log_obs, scratch_i, scratch_v) == Status::ok);
  }
};
Tables g_tiger, g_random;

template <class Model = TabularGenerative>
Model tabular_tiger() {
  test::make_tiger(g_tiger.storage);
  Model m;
  g_tiger.build(m);
  return m;
}

// Every state of a tabular model, as the sample states.
template <class Model>
ConformanceReport check_tabular(const Model& m) {
  return model::check_conformance(m, m.pomdp().num_states, [](int i) { return i; });
}

// The default mission's initial belief, plus the goal (the largest reward)
// and an obstacle's centre (the penalty).
struct Beacon {
  beacon::Scenario mission = beacon::default_scenario();
  sparse::ParticleBelief<beacon::Point2, 16> belief;
  beacon::Point2 states[10];

  Beacon() {
    REQUIRE(beacon::sample_initial_belief(mission, 8, 3, belief) == Status::ok);
    for (std::size_t i = 0; i < 8; ++i) states[i] = belief.state(i);
    states[8] = mission.model.goal;
    REQUIRE(mission.model.obstacles.size() > 0);
    states[9] = mission.model.obstacles[0].center;
  }
  std::span<const beacon::Point2> samples() const { return states; }
};

void show(const ConformanceReport& r) { MESSAGE(r.message << " (" << r.comparisons << " comparisons)"); }

// One ulp up.
double ulp_up(double v) { return std::nextafter(v, std::numeric_limits<double>::infinity()); }

// ---- Broken models: each breaks one promise of the interface. ----

struct NoActions : TabularGenerative {
  int num_actions() const { return 0; }
};

struct DiscountAboveOne : TabularGenerative {
  double discount() const { return 1.5; }
};

// Draws depend on how often the model was called: a generator kept inside
// the model instead of the stream passed in.
struct HiddenCounter : TabularGenerative {
  mutable std::uint32_t calls = 0;
  Noise draw_noise(const RandomStream& s, std::uint32_t i) const { return s.block(i + calls++); }
  State step(State x, int a, const RandomStream& s, std::uint32_t i) const { return apply(x, a, draw_noise(s, i)); }
};

// step() ignores the noise: it moves by the action alone.
struct StepIgnoresNoise : beacon::BeaconModel {
  using BeaconModel::BeaconModel;
  State step(const State& x, int a, const RandomStream&, std::uint32_t) const { return apply(x, a, Noise{}); }
};

// The bound is that of the escape reward, not of the tiger's.
struct RewardBoundTooSmall : TabularGenerative {
  double max_abs_reward() const { return 10.0; }
};

// Tiger's reward depends on the action.
struct LyingStateOnly : TabularGenerative {
  bool state_only_reward() const { return true; }
};

// The likelihood says listening is never wrong, while the sampler hears the
// wrong side 15% of the time.
struct ImpossibleObservation : TabularGenerative {
  double log_observation(Observation z, State x, int a) const {
    if (a == 0 && z != x) return -std::numeric_limits<double>::infinity();
    return TabularGenerative::log_observation(z, x, a);
  }
};

// The batch hooks, one ulp off in one entry.
struct BatchNoiseOffByUlp : beacon::BeaconModel {
  using BeaconModel::BeaconModel;
  void draw_noises(const RandomStream& s, std::size_t n, Noise* out) const {
    BeaconModel::draw_noises(s, n, out);
    out[n / 2].first = ulp_up(out[n / 2].first);
  }
};
struct BatchRewardsOffByUlp : beacon::BeaconModel {
  using BeaconModel::BeaconModel;
  void rewards(const State* xs, std::size_t n, double* out) const {
    BeaconModel::rewards(xs, n, out);
    out[n - 1] = ulp_up(out[n - 1]);
  }
};
struct SuccessorRewardsOffByUlp : beacon::BeaconModel {
  using BeaconModel::BeaconModel;
  void successor_rewards(const State& x, int a, const Noise* noise, std::size_t n, double* out) const {
    BeaconModel::successor_rewards(x, a, noise, n, out);
    out[0] = ulp_up(out[0]);
  }
};

// The split likelihood drops the variance's log for readings far from the
// beacon's offset: right for the reading sampled in x', wrong for the same
// reading weighed in another state.
struct LikelihoodTermsOffForMisfits : beacon::BeaconModel {
  using BeaconModel::BeaconModel;
  double log_observation_with(const Observation& z, const LikelihoodTerms& t) const {
    const double ex = z.x - t.offset.x, ey = z.y - t.offset.y;
    if (ex * ex + ey * ey > 10.0 * t.two_var) return -(ex * ex + ey * ey) / t.two_var;
    return BeaconModel::log_observation_with(z, t);
  }
};

// Transition noise from a seed of its own: the same for every run seed.
struct IgnoresSeed : TabularGenerative {
  Noise draw_noise(const RandomStream& s, std::uint32_t i) const {
    return RandomStream(0, s.key(), Purpose::transition).block(i);
  }
  void draw_noises(const RandomStream& s, std::size_t n, Noise* out) const {
    for (std::size_t i = 0; i < n; ++i) out[i] = draw_noise(s, static_cast<std::uint32_t>(i));
  }
  State step(State x, int a, const RandomStream& s, std::uint32_t i) const { return apply(x, a, draw_noise(s, i)); }
};

// Transition noise that ignores the draw index: every child of a node alike.
struct IgnoresIndex : TabularGenerative {
  Noise draw_noise(const RandomStream& s, std::uint32_t) const { return s.block(0); }
  void draw_noises(const RandomStream& s, std::size_t n, Noise* out) const {
    for (std::size_t i = 0; i < n; ++i) out[i] = s.block(0);
  }
  State step(State x, int a, const RandomStream& s, std::uint32_t i) const { return apply(x, a, draw_noise(s, i)); }
};

// Tiger's frontier bounds done right: at most 10 (a door away from the tiger)
// per step, and the value of listening forever (action 0, blind), exactly.
double tiger_steps(int k, double per_step) {
  double sum = 0.0, g = 1.0;
  for (int t = 0; t < k; ++t, g *= 0.95) sum += g * per_step;
  return sum;
}
struct TigerWithBounds : TabularGenerative {
  double upper_bound(State, int k) const { return tiger_steps(k, 10.0); }
  double lower_bound(State, int k) const { return tiger_steps(k, -1.0); }
};
// An upper bound below what one step can earn (opening the right door pays 10).
struct UpperBoundTooSmall : TigerWithBounds {
  double upper_bound(State, int k) const { return tiger_steps(k, 5.0); }
};
// A lower bound no blind policy reaches: listening costs 1 per step.
struct LowerBoundTooLarge : TigerWithBounds {
  double lower_bound(State, int k) const { return tiger_steps(k, -0.5); }
};

}  // namespace

TEST_CASE("shipped models pass: BeaconModel on the default mission") {
  const Beacon b;
  const beacon::BeaconModel m(b.mission.model);
  ConformanceReport r;
  {
    test::AllocationGuard guard;
    r = model::check_conformance(m, b.samples());
    CHECK(guard.allocations() == 0);
  }
  show(r);
  CHECK(r.ok());
  CHECK(std::strcmp(r.message, "ok") == 0);
  CHECK(r.comparisons > 10000);
}

TEST_CASE("shipped models pass: TabularGenerative on Tiger and on a seeded random problem") {
  const ConformanceReport tiger = check_tabular(tabular_tiger());
  show(tiger);
  CHECK(tiger.ok());
  // Zero entries in the rows (sparsity 0.3) exercise impossible observations,
  // which must never be sampled.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    test::make_random(g_random.storage, kS, kA, kZ, seed, 0.9, 0.3);
    TabularGenerative m;
    g_random.build(m);
    const ConformanceReport r = check_tabular(m);
    show(r);
    CAPTURE(seed);
    CHECK(r.ok());
    CHECK(r.comparisons > 1000);
  }
}

TEST_CASE("frontier bounds that keep their contract pass, with the blind action named or found") {
  const TigerWithBounds m = tabular_tiger<TigerWithBounds>();
  ConformanceReport r = check_tabular(m);
  show(r);
  CHECK(r.ok());
  model::ConformanceOptions o;
  o.blind_action = 0;  // listen
  o.bound_steps = 6;
  r = model::check_conformance(
      m, 2, [](int i) { return i; }, o);
  CHECK(r.ok());
  o.blind_action = 1;  // opening the left door is no blind policy for -1 per step: -100 behind it
  r = model::check_conformance(
      m, 2, [](int i) { return i; }, o);
  CHECK(r.failed == Conformance::lower_bound);
  o.blind_action = 3;
  r = model::check_conformance(
      m, 2, [](int i) { return i; }, o);
  CHECK(r.failed == Conformance::bad_input);
}

TEST_CASE("the options: chosen seeds and actions, and bad inputs are reported as such") {
  const TabularGenerative m = tabular_tiger();
  const std::uint64_t seeds[] = {42};
  const int actions[] = {0, 2};
  model::ConformanceOptions o;
  o.seeds = seeds;
  o.actions = actions;
  o.draws = 64;
  CHECK(model::check_conformance(
            m, 2, [](int i) { return i; }, o)
            .ok());
  const int bad_action[] = {3};
  o.actions = bad_action;
  const ConformanceReport r = model::check_conformance(
      m, 2, [](int i) { return i; }, o);
  show(r);
  CHECK(r.failed == Conformance::bad_input);
  CHECK(r.action == 3);
  CHECK(model::check_conformance(m, 0, [](int i) { return i; }).failed == Conformance::bad_input);
}

TEST_CASE("broken models fail, each for its own reason") {
  SUBCASE("num_actions() == 0") {
    const ConformanceReport r = check_tabular(tabular_tiger<NoActions>());
    show(r);
    CHECK(r.failed == Conformance::num_actions);
  }
  SUBCASE("discount() == 1.5") {
    const ConformanceReport r = check_tabular(tabular_tiger<DiscountAboveOne>());
    show(r);
    CHECK(r.failed == Conformance::discount);
  }
  SUBCASE("draws from a hidden counter") {
    const ConformanceReport r = check_tabular(tabular_tiger<HiddenCounter>());
    show(r);
    CHECK(r.failed == Conformance::repeatable);
    // Found on the first draw of the first sample.
    CHECK(r.state == 0);
    CHECK(r.action == 0);
    CHECK(r.index == 0);
    CHECK(r.has_seed);
    CHECK(r.seed == 1);
  }
  SUBCASE("step that ignores the noise") {
    const Beacon b;
    const ConformanceReport r = model::check_conformance(StepIgnoresNoise(b.mission.model), b.samples());
    show(r);
    CHECK(r.failed == Conformance::step_matches_apply);
    CHECK(r.state == 0);
  }
  SUBCASE("max_abs_reward() below the largest |reward|") {
    const ConformanceReport r = check_tabular(tabular_tiger<RewardBoundTooSmall>());
    show(r);
    CHECK(r.failed == Conformance::max_abs_reward);
    CHECK(r.action == 1);  // opening the tiger's door: -100
  }
  SUBCASE("a lying state_only_reward()") {
    const ConformanceReport r = check_tabular(tabular_tiger<LyingStateOnly>());
    show(r);
    CHECK(r.failed == Conformance::state_only_reward);
    CHECK(r.action == 1);  // the first action whose reward differs from action 0's
  }
  SUBCASE("a sampled observation with -inf log-likelihood") {
    const ConformanceReport r = check_tabular(tabular_tiger<ImpossibleObservation>());
    show(r);
    CHECK(r.failed == Conformance::observation_likelihood);
    CHECK(r.action == 0);
  }
  SUBCASE("draw_noises one ulp off") {
    const Beacon b;
    const ConformanceReport r = model::check_conformance(BatchNoiseOffByUlp(b.mission.model), b.samples());
    show(r);
    CHECK(r.failed == Conformance::batch_noises);
    CHECK(r.index == 8);  // n / 2 of the 16 draws
  }
  SUBCASE("rewards one ulp off") {
    const Beacon b;
    const ConformanceReport r = model::check_conformance(BatchRewardsOffByUlp(b.mission.model), b.samples());
    show(r);
    CHECK(r.failed == Conformance::batch_rewards);
    CHECK(r.index == 15);
  }
  SUBCASE("successor_rewards one ulp off") {
    const Beacon b;
    const ConformanceReport r = model::check_conformance(SuccessorRewardsOffByUlp(b.mission.model), b.samples());
    show(r);
    CHECK(r.failed == Conformance::successor_rewards);
    CHECK(r.index == 0);
  }
  SUBCASE("likelihood terms that disagree with log_observation off the sampled state") {
    const Beacon b;
    const ConformanceReport r = model::check_conformance(LikelihoodTermsOffForMisfits(b.mission.model), b.samples());
    show(r);
    CHECK(r.failed == Conformance::likelihood_terms);
    CHECK(std::string(r.message).find("likelihood_terms(x, a)") != std::string::npos);
  }
  SUBCASE("noise that ignores the seed") {
    const ConformanceReport r = check_tabular(tabular_tiger<IgnoresSeed>());
    show(r);
    CHECK(r.failed == Conformance::seeded);
    CHECK(std::strstr(r.message, "never with the seed") != nullptr);
  }
  SUBCASE("an upper bound below one step's reward") {
    const ConformanceReport r = check_tabular(tabular_tiger<UpperBoundTooSmall>());
    show(r);
    CHECK(r.failed == Conformance::upper_bound);
    CHECK(r.action != 0);  // a door (listening earns -1)
  }
  SUBCASE("a lower bound above every blind policy's value") {
    const ConformanceReport r = check_tabular(tabular_tiger<LowerBoundTooLarge>());
    show(r);
    CHECK(r.failed == Conformance::lower_bound);
    // Each door pays 10 in one state, but no one action pays -0.5 or more in both.
    CHECK(std::strstr(r.message, "no single action") != nullptr);
  }
  SUBCASE("noise that ignores the draw index") {
    const ConformanceReport r = check_tabular(tabular_tiger<IgnoresIndex>());
    show(r);
    CHECK(r.failed == Conformance::seeded);
    CHECK(std::strstr(r.message, "never with the draw index") != nullptr);
  }
}
