#pragma once
// The open-loop baseline: the best fixed action sequence of length L, chosen
// on the belief's particles, then flown blind (the readings are not used
// while it runs). Every sequence of A^L is scored on the same particles and
// the same transition noise (common random numbers):
//     J(a_0 .. a_{L-1}) = sum_i w_i [ sum_{t<L} gamma^t R(x_i,t, a_t) + gamma^L F(x_i,L) ]
// with F the frontier value (frontier_value.hpp). L is the largest length
// with A^L <= kMaxSequences, at most kMaxLength. After L steps it chooses the
// next sequence from the belief it is then given (so over a long episode it
// is blind in segments of L steps). No heap: the sequence is a fixed array.
#include <cstdint>
#include <limits>

#include "sextant/base/deadline.hpp"
#include "sextant/base/random.hpp"
#include "sextant/baseline/frontier_value.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/sparse/particle_belief.hpp"
#include "sextant/sparse/sparse_types.hpp"

namespace sextant::baseline {

inline constexpr int kOpenLoopMaxLength = 8;
inline constexpr std::uint64_t kOpenLoopMaxSequences = 4096;

// The sequence length for A actions: the largest L <= kOpenLoopMaxLength with
// A^L <= kOpenLoopMaxSequences (at least 1).
constexpr int open_loop_length(int num_actions) {
  int length = 1;
  std::uint64_t count = static_cast<std::uint64_t>(num_actions);
  while (length < kOpenLoopMaxLength && count * static_cast<std::uint64_t>(num_actions) <= kOpenLoopMaxSequences) {
    count *= static_cast<std::uint64_t>(num_actions);
    ++length;
  }
  return length;
}

template <model::GenerativeModel Model, typename Profile>
class OpenLoopPolicy {
 public:
  using State = typename Model::State;
  using Result = sparse::SparseResult<Profile::kMaxActions>;
  static constexpr const char* kName = "open-loop";

  // A new episode: the next call chooses a new sequence.
  void reset() { next_ = length_ = 0; }

  template <std::size_t M>
  Result plan(const Model& model, const sparse::ParticleBelief<State, M>& belief, const sparse::SparseParams& params,
              const Deadline& deadline) {
    Result r;
    r.num_actions = model.num_actions();
    r.bounds_valid = false;
    if (r.num_actions < 1 || r.num_actions > Profile::kMaxActions || belief.size() == 0) {
      r.status = Status::invalid_argument;
      r.outcome = Outcome::invalid;
      return r;
    }
    if (next_ >= length_) choose(model, belief, params, deadline, r);
    r.action = sequence_[next_++];
    return r;
  }

  // The value J of the sequence chosen last, on the particles it was chosen on.
  double chosen_value() const { return value_; }

 private:
  template <std::size_t M>
  void choose(const Model& model, const sparse::ParticleBelief<State, M>& belief, const sparse::SparseParams& params,
              const Deadline& deadline, Result& r) {
    const int a_count = model.num_actions();
    const int length = open_loop_length(a_count);
    std::uint64_t sequences = 1;
    for (int t = 0; t < length; ++t) sequences *= static_cast<std::uint64_t>(a_count);
    constexpr std::uint64_t kKey = 0x0BE7100Bull;
    const RandomStream noise(params.seed, kKey, Purpose::transition);
    const double gamma = model.discount();
    double best = -std::numeric_limits<double>::infinity();
    int actions[kOpenLoopMaxLength] = {};
    for (std::uint64_t s = 0; s < sequences; ++s) {
      if (s > 0 && deadline.expired()) {
        r.status = Status::deadline_reached;
        r.outcome = Outcome::deadline;
        break;
      }
      std::uint64_t code = s;
      for (int t = 0; t < length; ++t) {
        actions[t] = static_cast<int>(code % static_cast<std::uint64_t>(a_count));
        code /= static_cast<std::uint64_t>(a_count);
      }
      double value = 0.0;
      for (std::size_t i = 0; i < belief.size(); ++i) {
        State x = belief.state(i);
        double ret = 0.0, g = 1.0;
        for (int t = 0; t < length; ++t) {
          ret += g * model.reward(x, actions[t]);
          // Draw (t, i) of one stream: the same noise for every sequence.
          x = model.step(x, actions[t], noise,
                         static_cast<std::uint32_t>(t) * static_cast<std::uint32_t>(M) + static_cast<std::uint32_t>(i));
          g *= gamma;
        }
        ret += g * frontier_value(model, x, 0);
        value += belief.weight(i) * ret;
      }
      if (value > best) {
        best = value;
        for (int t = 0; t < length; ++t) sequence_[t] = actions[t];
      }
    }
    value_ = best;
    length_ = length;
    next_ = 0;
  }

  int sequence_[kOpenLoopMaxLength] = {};
  int length_ = 0;
  int next_ = 0;
  double value_ = 0.0;
};

}  // namespace sextant::baseline
