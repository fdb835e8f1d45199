#include "io/random_pomdp.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sextant/base/random.hpp"

namespace sextant::io {
namespace {

// Stream keys: one per table, so that changing one table's layout never
// changes the numbers of another.
constexpr std::uint64_t kTransitionKey = 1;
constexpr std::uint64_t kObservationKey = 2;
constexpr std::uint64_t kRewardKey = 3;

// A row uniform on the simplex: n i.i.d. Exp(1) draws, normalised.
void simplex_row(const RandomStream& stream, double* row, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    row[i] = -std::log1p(-stream.uniform(static_cast<std::uint32_t>(i)));  // uniform in [0,1): finite, >= 0
    sum += row[i];
  }
  if (!(sum > 0.0)) {  // every draw exactly 0: probability 2^(-53 n); keep the row a distribution anyway
    for (std::size_t i = 0; i < n; ++i) row[i] = 1.0 / static_cast<double>(n);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) row[i] /= sum;
}

void check(const RandomPomdpSpec& p) {
  const auto in_range = [](int v, int cap, const char* what) {
    if (v < 1 || v > cap) {
      throw std::invalid_argument(std::string("make_random_pomdp: ") + what + " must be in [1, " + std::to_string(cap) +
                                  "], got " + std::to_string(v));
    }
  };
  in_range(p.states, kMaxStates, "states");
  in_range(p.actions, kMaxActions, "actions");
  in_range(p.observations, kMaxObservations, "observations");
  const std::uint64_t S = static_cast<std::uint64_t>(p.states), A = static_cast<std::uint64_t>(p.actions),
                      Z = static_cast<std::uint64_t>(p.observations);
  if (A * S * S + A * S * Z + S * A > kMaxTableEntries) {
    throw std::invalid_argument("make_random_pomdp: A*S*S + A*S*Z + S*A must be at most 2^27 table entries");
  }
  if (!(p.discount > 0.0 && p.discount <= 1.0))
    throw std::invalid_argument("make_random_pomdp: discount must be in (0, 1]");
  // The bound keeps reward_max - reward_min finite.
  if (!(std::fabs(p.reward_min) <= kMaxRandomReward && std::fabs(p.reward_max) <= kMaxRandomReward &&
        p.reward_min <= p.reward_max)) {
    throw std::invalid_argument("make_random_pomdp: need reward_min <= reward_max, both in [-1e12, 1e12]");
  }
}

}  // namespace

PomdpTables make_random_pomdp(const RandomPomdpSpec& p) {
  check(p);
  const auto S = static_cast<std::size_t>(p.states);
  const auto A = static_cast<std::size_t>(p.actions);
  const auto Z = static_cast<std::size_t>(p.observations);
  PomdpTables m;
  m.num_states = p.states;
  m.num_actions = p.actions;
  m.num_observations = p.observations;
  m.discount = p.discount;
  m.transition.resize(A * S * S);
  m.observation.resize(A * S * Z);
  m.reward.resize(S * A);
  m.initial_belief.assign(S, 1.0 / static_cast<double>(S));

  const RandomStream transition(p.seed, kTransitionKey, Purpose::problem);
  const RandomStream observation(p.seed, kObservationKey, Purpose::problem);
  const RandomStream reward(p.seed, kRewardKey, Purpose::problem);
  for (std::size_t a = 0; a < A; ++a) {
    for (std::size_t s = 0; s < S; ++s) {
      const auto a32 = static_cast<std::uint32_t>(a), s32 = static_cast<std::uint32_t>(s);
      simplex_row(transition.derive(a32, s32), &m.transition[(a * S + s) * S], S);
      simplex_row(observation.derive(a32, s32), &m.observation[(a * S + s) * Z], Z);
    }
  }
  const double width = p.reward_max - p.reward_min;
  for (std::size_t i = 0; i < S * A; ++i) {
    // fmin: rounding of min + width * u must not step past max.
    m.reward[i] = std::fmin(p.reward_max, p.reward_min + width * reward.uniform(static_cast<std::uint32_t>(i)));
  }
  return m;
}

}  // namespace sextant::io
