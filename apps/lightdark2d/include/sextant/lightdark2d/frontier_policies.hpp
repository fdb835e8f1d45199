#pragma once
// LightDark2D with frontier policies (sextant/model/knowledge.hpp): at the
// tree's deepest level the robot may hand over to one of 16 fixed policies,
// and the leaf is worth the best of them under the leaf's belief. Two kinds,
// both ending with "walk north until the goal is reached", which uses the
// goal status the robot observes itself:
//
//   - "read" (7): walk m steps east (m = 1..7), read the position with
//     the last of those steps' reading,
//     walk sideways n = round(o_x - 2) steps toward the gap's axis x = 2 as
//     the reading o says (west for n > 0), then north. It acts on a reading
//     it makes itself, so its value from a belief is the belief's mean of
//     its value from each state; which m is best is decided under the
//     belief: for a wide belief in the dark, the m that brings the most
//     particles into the light.
//   - "blind" (9): walk j steps sideways (j = -7..1, west for j < 0), then
//     north. With a sharp belief, the walk home.
//
// L(x), the value of a policy from an active state x, is a lower bound on its
// expected return. Each policy succeeds on an event G of the noise that is
// checked without sampling, and whose probability is bounded below in closed
// form; outside G the return is counted at W, the least any return from an
// active state can be (a collision on the first move, after its step cost:
// -1 + gamma (-100); every later collision, and never ending, pays more). On
// G the robot reaches the goal after at most T moves and so earns at least
// v(T) = -(1 - gamma^T) / (1 - gamma) + 100 gamma^T (earlier is worth more).
// Then E[return] >= P(G) v(T) + (1 - P(G)) W >= p v(T) + (1 - p) W for any
// p <= P(G), since v(T) >= W.
//
// The event G bounds the errors. The partial sums of the motion noise on each
// axis stay within c, for each phase of the policy on its own (before the
// reading c = 0.3 on both axes; after it 0.35 on x and 0.5 on y): Levy's
// maximal inequality for sums of independent symmetric steps gives
// P(max_{t<=n} |S_t| >= c) <= 2 P(|S_n| >= c) = 2 erfc(c / (s sqrt(2 n))),
// s the motion noise of one move. Axes, phases and the reading draw
// independent noise, so the probabilities multiply. On G every place the
// robot can be lies in a few boxes (a straight move between two points of a
// box stays in it), which must be free of obstacles and inside the area: the
// east walk's, the sideways leg's, and the northward leg's, whose x-span is
// within 1.5 m of the gap's axis, so it passes the gap and enters the goal's
// span. Where the sideways leg ends within the goal's rows, the robot is in
// the goal then (or was earlier); where it ends south of them, each move
// north ends at most 1 + 2 c past the one before, less than the goal's 3 m
// of height, so the first move that ends north of its south edge ends in the
// goal: at most ceil(7 - (y - c)) moves. A start north of the goal's rows
// (by the drift) gets W.
//
// The reading. Taken at q, w = q - 2 from the gap's axis, it gives
// o = q + e, e ~ N(0, sigma(q)^2), and the robot ends its sideways leg at
// 2 + w - round(w + e) (before drift). That is within M = 1.5 - 0.35 of the
// axis, which with the drift keeps it inside the gap, for every e with
// |e| < a(w) = min(w - n_lo + 0.5, n_hi + 0.5 - w), n_lo and n_hi the least
// and the greatest integer within M of w (the readings that round to them
// and to every integer between). So P(success | q) >= P(|e| < a(w)) >=
// 1 - erfc(a / (sigma_max sqrt 2)), with a the least a(w) and sigma_max the
// largest sigma(q) over the places q within c of the nominal one (at one of
// the interval's ends, lightdark2d.hpp). a(w) is a saw-tooth of w
// that never falls below M - 0.5: where w moves by 0.6 the least value is
// found at the interval's ends or is M - 0.5, after a tooth.
//
// States whose boxes are not free get W. An event state is worth its own
// reward (+100, -100, or 0 once ended).
//
// The normal tail comes from std::erfc: these policies run in host planners
// (the suite, docs/lightdark2d.md), not in a firmware image.
#include <array>
#include <cmath>

#include "sextant/lightdark2d/lightdark2d.hpp"

namespace sextant::lightdark2d {

// The read policies' first legs: east m steps, then the reading.
inline constexpr int kReadSteps[] = {1, 2, 3, 4, 5, 6, 7};
inline constexpr int kReadPolicies = static_cast<int>(sizeof(kReadSteps) / sizeof(kReadSteps[0]));
inline constexpr int kBlindSteps[] = {-7, -6, -5, -4, -3, -2, -1, 0, 1};
inline constexpr int kBlindPolicies = static_cast<int>(sizeof(kBlindSteps) / sizeof(kBlindSteps[0]));

// The error bounds of the event G (metres): the motion noise's partial sums
// before the reading (both axes) and after it on x and on y.
inline constexpr double kApproachDrift = 0.3;
inline constexpr double kRouteDriftX = 0.35;
inline constexpr double kRouteDriftY = 0.5;
// Moves counted by the tables of the maximal-inequality bound; a policy that
// could need more is worth W.
inline constexpr int kMaxPolicyMoves = 64;

class LightDark2DWithFrontierPolicies : public LightDark2D {
 public:
  LightDark2DWithFrontierPolicies() {
    for (int n = 0; n <= kMaxPolicyMoves; ++n) {
      approach_[static_cast<std::size_t>(n)] = stays_within(kApproachDrift, n);
      route_x_[static_cast<std::size_t>(n)] = stays_within(kRouteDriftX, n);
      route_y_[static_cast<std::size_t>(n)] = stays_within(kRouteDriftY, n);
    }
  }

  // The policies hand over in place of the leaf's last decision, so the
  // rewards are not treated as the state's alone (knowledge.hpp).
  static constexpr bool state_only_reward() { return false; }
  static constexpr int frontier_policy_count() { return kReadPolicies + kBlindPolicies; }

  // Policy q: the read policies first, then the blind walks.
  double frontier_policy_value(const State& x, int q) const {
    if (x.status != kActive) return reward(x, 0);
    return q < kReadPolicies ? read_value(x, kReadSteps[q]) : blind_value(x, kBlindSteps[q - kReadPolicies]);
  }

  // The least return from an active state: a collision on the first move.
  static constexpr double worst_return() { return kStepReward + kDiscount * kCollisionReward; }

  // The return of reaching the goal on move `moves`: -1 for each state before it, +100 then.
  static double arrival_value(int moves) {
    double g = 1.0;
    for (int t = 0; t < moves; ++t) g *= kDiscount;
    return kStepReward * (1.0 - g) / (1.0 - kDiscount) + kGoalReward * g;
  }

  // The blind walk: j steps sideways from x, then north until the goal.
  double blind_value(const State& x, int j) const {
    if (!in_box(x.x, x.y, kArea)) return worst_return();
    const double end_x = x.x + static_cast<double>(j);
    const double off = end_x < kGapAxis ? kGapAxis - end_x : end_x - kGapAxis;
    // The drift the northward leg can take on x and stay inside the gap.
    const double drift_x = kGapHalfWidth - off - 1e-9;
    // Never north of the goal; without a sideways leg, south of it.
    if (!(drift_x > 0.0) || !(x.y + kRouteDriftY <= kGoal.y_max) || (j == 0 && !(x.y < kGoal.y_min))) {
      return worst_return();
    }
    const int sideways = j < 0 ? -j : j;
    const int moves = sideways + north_moves(x.y - kRouteDriftY);
    if (moves > kMaxPolicyMoves) return worst_return();
    const Box leg = {(j < 0 ? end_x : x.x) - drift_x, (j < 0 ? x.x : end_x) + drift_x, x.y - kRouteDriftY,
                     x.y + kRouteDriftY};
    if (sideways > 0 && box_blocked(leg)) return worst_return();
    const double p = stays_within(drift_x, moves) * route_y_[static_cast<std::size_t>(moves)];
    return bounded(p, moves);
  }

  // The read policy: |m| steps east (m > 0) or west, the reading of the last
  // of them, sideways by the reading, north.
  double read_value(const State& x, int m) const {
    if (!in_box(x.x, x.y, kArea) || m == 0) return worst_return();
    const double c = kApproachDrift;
    const int first = m < 0 ? -m : m;
    const double read_x = x.x + static_cast<double>(m);
    if (box_blocked(Box{(m < 0 ? read_x : x.x) - c, (m < 0 ? x.x : read_x) + c, x.y - c, x.y + c})) {
      return worst_return();
    }
    const double p_approach = approach_[static_cast<std::size_t>(first)] * approach_[static_cast<std::size_t>(first)];
    // The reading's place q: w = q - 2 within [w1, w2].
    const double w1 = read_x - c - kGapAxis, w2 = read_x + c - kGapAxis;
    if (!(w1 > -kMaxPolicyMoves && w2 < kMaxPolicyMoves)) return worst_return();
    constexpr double kM = kGapHalfWidth - kRouteDriftX;
    const auto n_lo = [](double w) { return std::floor(w - kM) + 1.0; };
    const auto n_hi = [](double w) { return std::ceil(w + kM) - 1.0; };
    const double left = std::floor(w2 - kM) > std::floor(w1 - kM) ? kM - 0.5 : w1 - n_lo(w1) + 0.5;
    const double right = std::ceil(w2 + kM) > std::ceil(w1 + kM) ? kM - 0.5 : n_hi(w2) + 0.5 - w2;
    const double a = left < right ? left : right;
    const double s_lo = light_sigma(read_x - c), s_hi = light_sigma(read_x + c);
    const double s = s_lo > s_hi ? s_lo : s_hi;
    const double p_read = 1.0 - std::erfc(a / (s * kSqrt2));
    // After the reading: at most this many sideways moves, then the north leg.
    const double lo = n_lo(w1), hi = n_hi(w2);
    const int sideways = static_cast<int>(-lo > hi ? -lo : hi);
    const double y_lo = x.y - c - kRouteDriftY, y_hi = x.y + c + kRouteDriftY;
    if (!(y_hi <= kGoal.y_max)) return worst_return();
    const int route = sideways + north_moves(y_lo);
    if (first + route > kMaxPolicyMoves) return worst_return();
    // The sideways leg runs between the reading's place and the end within
    // M of the gap's axis, with the drift after the reading.
    const double west = (w1 < -kM ? w1 : -kM) + kGapAxis - kRouteDriftX;
    const double east = (w2 > kM ? w2 : kM) + kGapAxis + kRouteDriftX;
    if (box_blocked(Box{west, east, y_lo, y_hi})) return worst_return();
    const std::size_t n = static_cast<std::size_t>(route);
    const double p = p_approach * p_read * route_x_[n] * route_y_[n];
    return bounded(p, first + route);
  }

 private:
  static constexpr double kSqrt2 = 1.4142135623730951;

  // North moves until a move ends at or north of the goal's south edge,
  // from a start at or north of y_lo (at least one).
  static int north_moves(double y_lo) {
    int k = 1;
    for (double t = y_lo + 1.0; t < kGoal.y_min && k <= kMaxPolicyMoves; t += 1.0) ++k;
    return k;
  }

  // A lower bound on P(max_{t <= n} |S_t| < c) for the sum of n moves' noise
  // on one axis (Levy's maximal inequality); 1 for no move.
  static double stays_within(double c, int n) {
    if (n <= 0) return 1.0;
    const double p = 1.0 - 2.0 * std::erfc(c / (kMotionStd * kSqrt2 * std::sqrt(static_cast<double>(n))));
    return p > 0.0 ? p : 0.0;
  }

  static double bounded(double p, int moves) {
    const double w = worst_return();
    return p * arrival_value(moves) + (1.0 - p) * w;
  }

  std::array<double, kMaxPolicyMoves + 1> approach_{};
  std::array<double, kMaxPolicyMoves + 1> route_x_{};
  std::array<double, kMaxPolicyMoves + 1> route_y_{};
};

}  // namespace sextant::lightdark2d
