#pragma once
// RockSample with a frontier family of tours (model/knowledge.hpp's
// frontier_family_value): the tree may end, at its deepest level, by handing
// over to the best of a family of fixed policies that visit rocks and exit.
//
// The family. A member is a tour: rocks i_1, ..., i_m, each at most once,
// then the exit. It walks the Manhattan way to each rock (inside the grid, so
// no move meets a wall), checks the rock there, samples it on "good" and
// checks it once more on "bad" (a step that does nothing, so that the tour's
// timing does not depend on the rocks), walks east and exits. At the rock
// the check is exact (eta = 2^0 = 1), so the member never samples a bad rock:
// from a state with rocks R it earns, with t_j the time it reaches i_j,
//     V_T(x) = sum_j [i_j good in R] 10 gamma^(t_j + 1) + 10 gamma^(t_exit),
// and its value from a belief is that sum with [i_j good] replaced by the
// belief's probability p_j that rock i_j is good: linear in the belief, as a
// frontier option must be. The empty tour is "always east".
//
// Two families (TourOrder):
//   - any: the rocks in any order. With G(S, j) the best continuation from
//     rock j's cell just after its two steps, S the rocks visited so far,
//         G(S, j) = max( 10 gamma^(n-1-x_j),
//                        max_{i not in S} gamma^d(j,i) (10 gamma p_i + gamma^2 G(S + i, i)) ),
//     computed from the full set down (S + i is a larger bit mask than S),
//     and from the robot's cell c
//         F(b) = max( 10 gamma^(n-1-x_c),  max_i gamma^d(c,i) (10 gamma p_i + gamma^2 G({i}, i)) ):
//     the best of every member exactly, in K^2 2^K terms and a table of
//     K 2^K doubles on the stack (16 KiB for RockSample(7, 8)).
//   - west_to_east: each rock after the one before in the map's west-to-east
//     order (x, then y), G indexed by the last rock alone: K^2 / 2 terms and
//     no table. RockSample(11, 11) and the Cortex-M7 image of (7, 8) use
//     this one: with 11 rocks the other's table is 176 KiB and its leaf 2^12
//     times the terms, and the image's sessions are measured within the
//     instruction budget at C = 1000 (docs/targets.md).
// A rock visited twice would be checked bad the second time, so a member that
// revisits earns no more than one that does not: "each at most once" loses
// nothing.
//
// Every member's rewards are 0 or +10, so 0 is the family's floor. The tours
// start from the robot's cell, which every particle of a RockSample belief
// shares (the moves are deterministic from a known start), so the family is
// valued from the first particle's cell.
//
// The leaf value h stays always-east's (Frontier::east): the tree's own last
// action is still one of the leaf's options.
#include <array>
#include <cstddef>

#include "sextant/model/knowledge.hpp"
#include "sextant/rocksample/rocksample_model.hpp"

namespace sextant::rocksample {

enum class TourOrder { any, west_to_east };

template <int K, TourOrder Order = TourOrder::any>
class RockSampleWithTours : public RockSampleModel<K> {
  using Base = RockSampleModel<K>;

 public:
  explicit RockSampleWithTours(const RockMap<K>& map) : Base(map, Frontier::east) {
    for (int i = 0; i < K; ++i) order_[static_cast<std::size_t>(i)] = i;
    // Insertion sort by (x, y): K is at most 16.
    for (int i = 1; i < K; ++i) {
      for (int j = i; j > 0 && west_of(order_[static_cast<std::size_t>(j)], order_[static_cast<std::size_t>(j - 1)]);
           --j) {
        const int t = order_[static_cast<std::size_t>(j)];
        order_[static_cast<std::size_t>(j)] = order_[static_cast<std::size_t>(j - 1)];
        order_[static_cast<std::size_t>(j - 1)] = t;
      }
    }
    double g = 1.0;
    for (double& p : gamma_pow_) {
      p = g;
      g *= kDiscount;
    }
    for (int j = 0; j < K; ++j) {
      exit_from_[static_cast<std::size_t>(j)] = exit_value(rock_cell(j).x);
      for (int i = 0; i < K; ++i) {
        walk_[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] =
            gamma_to(manhattan(rock_cell(j), rock_cell(i)));
      }
    }
  }

  // The rocks in the map's west-to-east order: a west_to_east tour visits
  // them in increasing position of this order.
  int rock_in_order(int position) const { return order_[static_cast<std::size_t>(position)]; }

  // F: the best member's value from cell (x, y), with p[i] the probability
  // that rock i is good; 0 once exited.
  double best_tour_value(const State& cell, const double* p) const {
    if (this->terminal(cell)) return 0.0;
    if constexpr (Order == TourOrder::any) {
      return best_tour_any_order(cell, p);
    } else {
      return best_tour_west_to_east(cell, p);
    }
  }

  // The best member's first steps from cell c: always-east, or the first
  // rock i, then the best continuation then[i] from it.
  double best_start(const State& cell, const double* p, const double* then) const {
    const Cell c{cell.x, cell.y};
    double best = exit_value(c.x);
    for (int i = 0; i < K; ++i) {
      const double v = visit_value(manhattan(c, rock_cell(i)), p[i], then[i]);
      best = v > best ? v : best;
    }
    return best;
  }

  double best_tour_any_order(const State& cell, const double* p) const {
    constexpr std::size_t kSets = std::size_t{1} << K;
    std::array<std::array<double, K>, kSets> after;  // G(S, j), j in S; every entry written before it is read
    for (std::size_t set = kSets - 1; set >= 1; --set) {
      // Each rock i not yet visited, seen from its arrival: its sample and
      // then the best continuation with i added (the inner terms of G, read
      // once per set rather than once per last rock).
      std::array<double, K> arrival{};
      std::array<int, K> next{};
      int open = 0;
      for (int i = 0; i < K; ++i) {
        if ((set >> i) & 1u) continue;
        const std::size_t ui = static_cast<std::size_t>(i);
        arrival[static_cast<std::size_t>(open)] = arrival_value(p[i], after[set | (std::size_t{1} << i)][ui]);
        next[static_cast<std::size_t>(open++)] = i;
      }
      for (int j = 0; j < K; ++j) {
        if (((set >> j) & 1u) == 0) continue;
        const std::size_t uj = static_cast<std::size_t>(j);
        double best = exit_from_[uj];
        for (int q = 0; q < open; ++q) {
          const std::size_t uq = static_cast<std::size_t>(q);
          const double v = walk_[uj][static_cast<std::size_t>(next[uq])] * arrival[uq];
          best = v > best ? v : best;
        }
        after[set][uj] = best;
      }
    }
    std::array<double, K> first{};  // G({i}, i)
    for (int i = 0; i < K; ++i) {
      first[static_cast<std::size_t>(i)] = after[std::size_t{1} << i][static_cast<std::size_t>(i)];
    }
    return best_start(cell, p, first.data());
  }

  double best_tour_west_to_east(const State& cell, const double* p) const {
    std::array<double, K> after{};  // G(j), by rock
    for (int pos = K - 1; pos >= 0; --pos) {
      const int j = order_[static_cast<std::size_t>(pos)];
      const Cell cj = rock_cell(j);
      double best = exit_value(cj.x);
      for (int next = pos + 1; next < K; ++next) {
        const int i = order_[static_cast<std::size_t>(next)];
        const double v = visit_value(manhattan(cj, rock_cell(i)), p[i], after[static_cast<std::size_t>(i)]);
        best = v > best ? v : best;
      }
      after[static_cast<std::size_t>(j)] = best;
    }
    return best_start(cell, p, after.data());
  }

  // The best member: a tour now, or one check from the robot's cell and then
  // the best tour for what it reported.
  double frontier_family_value(const State* x, const double* w, std::size_t n, double total) const {
    if (n == 0 || total <= 0.0 || this->terminal(x[0])) return 0.0;
    // Each rock's good mass.
    std::array<double, K> p{};
    for (std::size_t m = 0; m < n; ++m) {
      for (int j = 0; j < K; ++j) {
        if (Base::good(x[m], j)) p[static_cast<std::size_t>(j)] += w[m];
      }
    }
    for (double& pi : p) pi /= total;
    double best = best_tour_value(x[0], p.data());
    for (int i = 0; i < K; ++i) {
      const double v = check_then_tour_value(x, w, n, i);
      best = v > best ? v : best;
    }
    return best;
  }

  // "Check rock i from here, then the best tour for the reading": the check
  // takes the first step, and each reading o (with probability P(o) under
  // the belief) leaves the belief's rocks good with probability
  // P(rock j good and o) / P(o); every tour pair (one per reading) is a
  // member, so the best pair is the best tour for each reading. In the
  // belief's weights, unnormalised.
  double check_then_tour_value(const State* x, const double* w, std::size_t n, int rock) const {
    const double right = this->correct(x[0], rock);
    std::array<double, K> p_good{}, p_bad{};
    double mass_good = 0.0, mass_bad = 0.0;
    // One pass over the particles: each reading's mass, and each rock's good
    // mass jointly with each reading (the weight of particle m times the
    // reading's likelihood there, written out for each reading so that it is
    // the same double as the likelihood of that reading).
    for (std::size_t m = 0; m < n; ++m) {
      const bool good_here = Base::good(x[m], rock);
      const double says_good = good_here ? right : 1.0 - right;
      mass_good += w[m] * says_good;
      mass_bad += w[m] * (1.0 - says_good);
      const double w_good = w[m] * says_good;
      const double w_bad = w[m] * (good_here ? 1.0 - right : right);
      for (int j = 0; j < K; ++j) {
        if (Base::good(x[m], j)) {
          p_good[static_cast<std::size_t>(j)] += w_good;
          p_bad[static_cast<std::size_t>(j)] += w_bad;
        }
      }
    }
    if (mass_good <= 0.0 || mass_bad <= 0.0) return 0.0;  // a sure reading teaches nothing
    for (int j = 0; j < K; ++j) {
      p_good[static_cast<std::size_t>(j)] /= mass_good;
      p_bad[static_cast<std::size_t>(j)] /= mass_bad;
    }
    const double total = mass_good + mass_bad;
    return kDiscount *
           (mass_good * best_tour_value(x[0], p_good.data()) + mass_bad * best_tour_value(x[0], p_bad.data())) / total;
  }
  double frontier_family_floor() const { return 0.0; }

  // At least every member's value from x: with the rocks of x known, a member
  // samples only good rocks, in some order, and exits, with check steps that
  // earn nothing in between; V_known(x) is the best such order without them.
  // A table lookup, where the family's own value of x alone is a programme.
  double frontier_family_bound(const State& x) const { return this->known_value(x); }

 private:
  Cell rock_cell(int i) const { return this->map().rocks[i]; }
  bool west_of(int a, int b) const {
    const Cell ca = rock_cell(a), cb = rock_cell(b);
    return ca.x < cb.x || (ca.x == cb.x && ca.y < cb.y);
  }
  static int manhattan(Cell a, Cell b) {
    const int dx = a.x > b.x ? a.x - b.x : b.x - a.x;
    const int dy = a.y > b.y ? a.y - b.y : b.y - a.y;
    return dx + dy;
  }
  double gamma_to(int d) const {
    const int last = static_cast<int>(gamma_pow_.size()) - 1;
    return gamma_pow_[static_cast<std::size_t>(d < 0 ? 0 : (d > last ? last : d))];
  }
  // Walk east from column x and exit: the exit's +10 at time n - 1 - x.
  double exit_value(int x) const { return gamma_to(this->size() - 1 - x) * kExitReward; }
  // Walk d cells to a rock, check it, sample it if good (at time d + 1),
  // then continue from there at time d + 2 with value `then`.
  double visit_value(int d, double p_good, double then) const { return gamma_to(d) * arrival_value(p_good, then); }
  // The same visit seen from its arrival at the rock: both families' terms.
  static double arrival_value(double p_good, double then) {
    return kDiscount * kGoodSample * p_good + kDiscount * kDiscount * then;
  }

  std::array<int, K> order_{};
  // Exponents reach 2 (n - 1) <= 30 cells between two cells of the grid.
  std::array<double, 4 * Base::kMaxSize> gamma_pow_{};
  // gamma^d(j, i), the walk from rock j to rock i, and the exit's value from
  // rock j's column: the constants of the any-order programme's inner loop.
  std::array<std::array<double, K>, K> walk_{};
  std::array<double, K> exit_from_{};
};

using RockSample78Tours = RockSampleWithTours<8>;
// RockSample(11, 11) keeps the west-to-east tours: in any order its table
// would be 176 KiB and each of a leaf's 23 programmes 2^12 times the terms.
using RockSample1111Tours = RockSampleWithTours<11, TourOrder::west_to_east>;
using RockSample78WestToEastTours = RockSampleWithTours<8, TourOrder::west_to_east>;

static_assert(model::HasFrontierFamily<RockSample78Tours>);
static_assert(model::HasLeafPolicies<RockSample78Tours>);
static_assert(model::HasFrontierFamily<RockSample78WestToEastTours>);

}  // namespace sextant::rocksample
