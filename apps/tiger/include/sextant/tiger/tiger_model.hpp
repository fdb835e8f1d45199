#pragma once
// The Tiger problem (Kaelbling, Littman & Cassandra 1998) written by hand
// against the model interface (sextant/model/generative_model.hpp): the
// smallest complete model, meant to be copied as the start of a new one
// (docs/adding-a-model.md walks through it).
//
// A tiger is behind the left or the right door. The robot may listen (cost 1,
// hears the tiger's side correctly 85% of the time) or open a door: +10 when
// the tiger is behind the other door, -100 when it is behind that one. After
// a door is opened the problem restarts with the tiger placed uniformly at
// random. It is the same problem as examples/tiger.pomdp and
// tests/support/test_models.hpp's make_tiger, so the exact planner's Q* on the
// table is the reference for the particle planners on this model.
#include <cstdint>
#include <limits>

#include "sextant/base/random.hpp"
#include "sextant/model/generative_model.hpp"

namespace sextant::tiger {

// States: which door hides the tiger.
inline constexpr int kTigerLeft = 0;
inline constexpr int kTigerRight = 1;
// Actions.
inline constexpr int kListen = 0;
inline constexpr int kOpenLeft = 1;
inline constexpr int kOpenRight = 2;
// Observations: which side the tiger was heard on.
inline constexpr int kHearLeft = 0;
inline constexpr int kHearRight = 1;

inline constexpr double kListenAccuracy = 0.85;
inline constexpr double kListenReward = -1.0;
inline constexpr double kTigerReward = -100.0;  // opening the tiger's door
inline constexpr double kEscapeReward = 10.0;   // opening the other door

class TigerModel {
 public:
  // Plain values (model::PlainValue): the planners keep thousands of them in
  // fixed arrays and copy them freely.
  using State = int;
  using Observation = int;
  // The randomness of one transition: where the tiger is put if a door is
  // opened. Drawn whatever the action, because the planners draw one noise
  // per particle and apply it under every action (common random numbers:
  // the actions are compared on the same draws).
  using Noise = int;

  // gamma in (0, 1]; the published Tiger values use 0.95.
  explicit constexpr TigerModel(double discount = 0.95) : discount_(discount) {}

  // The planners size their loops and the root's result by it.
  constexpr int num_actions() const { return 3; }
  constexpr double discount() const { return discount_; }

  // Draw `index` of the stream passed in, never a generator of the model's
  // own: the planners give each node and purpose its own stream, so the same
  // seed reproduces a whole tree on every target. below() is exact integer
  // arithmetic on Philox bits, so the draw is the same everywhere.
  constexpr Noise draw_noise(const RandomStream& stream, std::uint32_t index) const {
    return static_cast<Noise>(stream.below(index, 2));
  }

  // The deterministic half of the transition: listening leaves the tiger
  // where it is; opening a door restarts the problem with the tiger on the
  // side the noise chose.
  constexpr State apply(State x, int a, Noise noise) const { return a == kListen ? x : noise; }

  // Kept as apply(x, a, draw_noise(...)) literally, so the two paths the
  // planners use can never disagree (the conformance kit checks they do not).
  constexpr State step(State x, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(x, a, draw_noise(stream, index));
  }

  // z ~ O(. | x', a), x' the state reached. Listening hears the true side
  // with probability 0.85; after opening a door the observation says nothing
  // (either side with probability 1/2), as in the Cassandra file.
  constexpr Observation sample_observation(State x_next, int a, const RandomStream& stream, std::uint32_t index) const {
    if (a != kListen) return static_cast<Observation>(stream.below(index, 2));
    return stream.uniform(index) < kListenAccuracy ? x_next : 1 - x_next;
  }

  // log O(z | x', a), the particle weights' update. The logarithms are
  // written as constants (the doubles nearest to log 0.85, log 0.15 and
  // log 0.5) rather than computed, so the weights do not depend on a target's
  // libm. An observation that is not a side is impossible: -infinity.
  constexpr double log_observation(Observation z, State x_next, int a) const {
    if (z != kHearLeft && z != kHearRight) return -std::numeric_limits<double>::infinity();
    if (a != kListen) return kLogHalf;
    return z == x_next ? kLogHit : kLogMiss;
  }

  // R(x, a): the expected immediate reward (here deterministic).
  constexpr double reward(State x, int a) const {
    if (a == kListen) return kListenReward;
    const int opened = a == kOpenLeft ? kTigerLeft : kTigerRight;
    return x == opened ? kTigerReward : kEscapeReward;
  }

  // The reward depends on the action, so the planners must evaluate it per
  // action and may refine the deepest level of the tree; claiming true here
  // would give wrong values (the conformance kit would catch it).
  constexpr bool state_only_reward() const { return false; }

  // max |R(x, a)|: the scale of the Theorem 3 error bound.
  constexpr double max_abs_reward() const { return -kTigerReward; }

  static constexpr double kLogHit = -0.16251892949777494;  // log 0.85
  static constexpr double kLogMiss = -1.8971199848858813;  // log 0.15
  static constexpr double kLogHalf = -0.6931471805599453;  // log 0.5

 private:
  double discount_;
};

// Checked where it is written: a model that misses a hook, or whose types
// are not plain values, fails here with the concept's requirement named.
static_assert(model::GenerativeModel<TigerModel>);

}  // namespace sextant::tiger
