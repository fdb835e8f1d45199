#include "sextant/beacon/beacon_model.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "sextant/base/vector_clones.hpp"
#include "sextant/model/batch.hpp"
#include "sextant/sparse/draws.hpp"

namespace sextant::beacon {

static_assert(model::GenerativeModel<BeaconModel>);

const char* to_string(NoiseLaw law) {
  switch (law) {
    case NoiseLaw::grows_with_distance: return "grows-with-distance";
    case NoiseLaw::paper_literal: return "paper-literal";
    case NoiseLaw::constant: return "constant";
  }
  return "unknown";
}

namespace {
bool finite(const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

Status validate(const BeaconParams& p) {
  if (p.beacons.empty() || p.actions.empty()) return Status::invalid_argument;
  for (const Point2& b : p.beacons) {
    if (!finite(b)) return Status::invalid_argument;
  }
  for (const Obstacle& o : p.obstacles) {
    if (!finite(o.center) || !(o.radius > 0.0) || !std::isfinite(o.radius) || !std::isfinite(o.penalty)) {
      return Status::invalid_argument;
    }
  }
  for (const Point2& a : p.actions) {
    if (!finite(a)) return Status::invalid_argument;
  }
  if (!finite(p.goal) || !(p.reward_scale >= 0.0) || !std::isfinite(p.reward_scale) || !(p.goal_epsilon > 0.0) ||
      !std::isfinite(p.goal_epsilon)) {
    return Status::invalid_argument;
  }
  if (!(p.motion_noise_var > 0.0) || !std::isfinite(p.motion_noise_var) || !(p.noise_base_var > 0.0) ||
      !std::isfinite(p.noise_base_var)) {
    return Status::invalid_argument;
  }
  if (!(p.discount > 0.0 && p.discount <= 1.0)) return Status::invalid_argument;
  return Status::ok;
}

BeaconModel::BeaconModel(const BeaconParams& params)
    : params_(&params), motion_sigma_(std::sqrt(params.motion_noise_var)) {
  double penalties = 0.0;
  for (const Obstacle& o : params.obstacles) penalties += std::fabs(o.penalty);
  max_abs_reward_ = params.reward_scale / params.goal_epsilon + penalties;
  for (const Point2& m : params.actions) longest_move_ = std::fmax(longest_move_, std::hypot(m.x, m.y));
  for (const Obstacle& o : params.obstacles) reach_bonus_ += std::fmax(0.0, -o.penalty);
}

namespace {

// The largest batch the kernels below take at once (longer ones are chunked).
constexpr std::size_t kChunk = 64;  // 1 KiB of coordinates on the stack

// out[i] = scale / (|p_i - goal| + epsilon) - the penalties of the obstacles
// containing p_i, for points given as coordinate arrays. One loop per term,
// each over contiguous arrays, so they vectorise.
SEXTANT_VECTOR_CLONES
void reward_kernel(const double* xs, const double* ys, std::size_t n, const BeaconParams& p, double* out) {
  const double gx = p.goal.x, gy = p.goal.y;
  const double scale = p.reward_scale, epsilon = p.goal_epsilon;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = xs[i] - gx, dy = ys[i] - gy;
    out[i] = scale / (std::sqrt(dx * dx + dy * dy) + epsilon);
  }
  for (const Obstacle& o : p.obstacles) {
    const double cx = o.center.x, cy = o.center.y, r2 = o.radius * o.radius, penalty = o.penalty;
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = xs[i] - cx, dy = ys[i] - cy;
      out[i] -= dx * dx + dy * dy <= r2 ? penalty : 0.0;
    }
  }
}

// The coordinates of apply(x, a, noise[i]): (x + move) + sigma * n, as apply computes them.
SEXTANT_VECTOR_CLONES
void successor_coordinates(double bx, double by, double sigma, const sparse::NormalPair* noise, std::size_t n,
                           double* xs, double* ys) {
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = bx + sigma * noise[i].first;
    ys[i] = by + sigma * noise[i].second;
  }
}

}  // namespace

void BeaconModel::rewards(const State* states, std::size_t n, double* out) const {
  double xs[kChunk], ys[kChunk];
  for (std::size_t start = 0; start < n; start += kChunk) {
    const std::size_t m = n - start < kChunk ? n - start : kChunk;
    for (std::size_t i = 0; i < m; ++i) {
      xs[i] = states[start + i].x;
      ys[i] = states[start + i].y;
    }
    reward_kernel(xs, ys, m, *params_, out + start);
  }
}

void BeaconModel::successor_rewards(const State& x, int a, const Noise* noise, std::size_t n, double* out) const {
  const Point2& move = params_->actions[static_cast<std::size_t>(a)];
  double xs[kChunk], ys[kChunk];
  for (std::size_t start = 0; start < n; start += kChunk) {
    const std::size_t m = n - start < kChunk ? n - start : kChunk;
    successor_coordinates(x.x + move.x, x.y + move.y, motion_sigma_, noise + start, m, xs, ys);
    reward_kernel(xs, ys, m, *params_, out + start);
  }
}

int BeaconModel::nearest_beacon(const State& x, double& distance) const {
  int best = 0;
  double best_sq = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < params_->beacons.size(); ++i) {
    const double dx = x.x - params_->beacons[i].x, dy = x.y - params_->beacons[i].y;
    const double sq = dx * dx + dy * dy;
    if (sq < best_sq) {
      best_sq = sq;
      best = static_cast<int>(i);
    }
  }
  distance = std::sqrt(best_sq);
  return best;
}

double BeaconModel::observation_variance(double d) const {
  const double base = params_->noise_base_var;
  switch (params_->noise_law) {
    case NoiseLaw::grows_with_distance: return base * (d > 1.0 ? d : 1.0);
    case NoiseLaw::paper_literal: return d > 1.0 ? base / d : base;
    case NoiseLaw::constant: return base;
  }
  return base;
}

BeaconModel::Observation BeaconModel::sample_observation(const State& x, int, const RandomStream& stream,
                                                         std::uint32_t index) const {
  double d = 0.0;
  const Point2& b = params_->beacons[static_cast<std::size_t>(nearest_beacon(x, d))];
  const double sigma = std::sqrt(observation_variance(d));
  const sparse::NormalPair n = sparse::normal_pair(stream, index);
  return {x.x - b.x + sigma * n.first, x.y - b.y + sigma * n.second};
}

BeaconModel::LikelihoodTerms BeaconModel::likelihood_terms(const State& x, int) const {
  double d = 0.0;
  const Point2& b = params_->beacons[static_cast<std::size_t>(nearest_beacon(x, d))];
  const double var = observation_variance(d);
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return {{x.x - b.x, x.y - b.y}, 2.0 * var, std::log(kTwoPi * var)};
}

double BeaconModel::log_observation(const Observation& z, const State& x, int a) const {
  return log_observation_with(z, likelihood_terms(x, a));
}

bool BeaconModel::in_obstacle(const State& x) const {
  for (const Obstacle& o : params_->obstacles) {
    const double dx = x.x - o.center.x, dy = x.y - o.center.y;
    if (dx * dx + dy * dy <= o.radius * o.radius) return true;
  }
  return false;
}

// reward_reach's hi for a state at distance `goal_distance` from the goal:
// the goal term at the least distance any state within reach can have; a
// negative penalty (a bonus) may apply anywhere. Non-increasing in the
// distance, every operation being monotone.
double BeaconModel::reach_hi(double goal_distance, int steps) const {
  const double t = static_cast<double>(steps);
  const double spread = t * motion_sigma_ * sparse::kNormalDrawBound;  // per axis
  const double reach = t * longest_move_ + spread * std::sqrt(2.0);
  const double near = std::fmax(0.0, goal_distance - reach);
  return goal_term(near) + reach_bonus_;
}

namespace {

// std::fmin, std::fmax and fmax(0, x) for the reach bounds' loops, inlined:
// the same values (a NaN operand is ignored as they ignore it, and the sign
// of a zero never reaches a result), without a libm call per comparison.
double lesser(double acc, double v) { return v < acc ? v : acc; }
double greater(double acc, double v) { return v > acc ? v : acc; }
double at_least_zero(double v) { return v > 0.0 ? v : 0.0; }

// hypot(dx, dy) <= limit, the same answer, without the hypot wherever the
// squares settle it: their sum is within a few ulps of hypot's square, far
// inside the 1e-10 either side that decides here.
bool within(double dx, double dy, double limit) {
  // hypot(dx, dy) >= max(dx, dy): a box this far off cannot meet the disc.
  if (dx > limit || dy > limit) return false;
  const double squares = dx * dx + dy * dy, limit2 = limit * limit;
  if (squares <= limit2 * (1.0 - 1e-10)) return true;
  if (squares >= limit2 * (1.0 + 1e-10)) return false;
  return std::hypot(dx, dy) <= limit;
}

// The box of half-width `spread` around x + t a, the blind action a's
// centre after t steps: its centre and its farthest corner's offsets from
// the goal.
struct BlindBox {
  double cx, cy, fx, fy;
};
BlindBox blind_box(const Point2& x, double t, const Point2& a, double spread, const Point2& goal) {
  const double cx = x.x + t * a.x, cy = x.y + t * a.y;
  return {cx, cy, std::fabs(goal.x - cx) + spread, std::fabs(goal.y - cy) + spread};
}

}  // namespace

// reward_reach's lo: the box around x + steps * a: the goal term at its
// farthest corner, minus every penalty whose disc meets the box.
double BeaconModel::reach_lo(const State& x, int steps, int blind_action) const {
  const BeaconParams& p = *params_;
  const double t = static_cast<double>(steps);
  const double spread = t * motion_sigma_ * sparse::kNormalDrawBound;  // per axis
  const BlindBox b = blind_box(x, t, p.actions[static_cast<std::size_t>(blind_action)], spread, p.goal);
  return minus_penalties(goal_term(std::hypot(b.fx, b.fy)), b.cx, b.cy, spread);
}

// The reward's goal term at `distance` from the goal.
double BeaconModel::goal_term(double distance) const {
  return params_->reward_scale / (distance + params_->goal_epsilon);
}

// v minus the penalty of every obstacle whose disc meets the box of
// half-width `spread` around (cx, cy), in the obstacles' order: of the
// `count` obstacles listed in `which` (indices, ascending), or of them all
// when `which` is null.
double BeaconModel::minus_penalties(double v, double cx, double cy, double spread, const std::uint8_t* which,
                                    std::size_t count) const {
  const auto& obstacles = params_->obstacles;
  const std::size_t m = which != nullptr ? count : obstacles.size();
  for (std::size_t k = 0; k < m; ++k) {
    const Obstacle& o = obstacles[which != nullptr ? which[k] : k];
    const double dx = at_least_zero(std::fabs(o.center.x - cx) - spread);
    const double dy = at_least_zero(std::fabs(o.center.y - cy) - spread);
    if (within(dx, dy, o.radius * (1.0 + 1e-9))) v -= at_least_zero(o.penalty);
  }
  return v;
}

sparse::RewardReach BeaconModel::reward_reach(const State& x, int steps, int blind_action) const {
  const BeaconParams& p = *params_;
  return {reach_lo(x, steps, blind_action), reach_hi(std::hypot(x.x - p.goal.x, x.y - p.goal.y), steps)};
}

double BeaconModel::reward_reach_greatest_hi(const State* xs, std::size_t n, int steps) const {
  const BeaconParams& p = *params_;
  if (n == 0) return -std::numeric_limits<double>::infinity();
  // The least hypot is one of a state whose squared distance is within
  // rounding of the least squared distance: only those take a hypot.
  const auto squared = [&](const State& x) {
    const double dx = x.x - p.goal.x, dy = x.y - p.goal.y;
    return dx * dx + dy * dy;
  };
  double least_squared = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) least_squared = lesser(least_squared, squared(xs[i]));
  const double candidate = least_squared * (1.0 + 1e-10);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (squared(xs[i]) <= candidate) nearest = lesser(nearest, std::hypot(xs[i].x - p.goal.x, xs[i].y - p.goal.y));
  }
  // hi is non-increasing in the distance: its greatest value over the states
  // is its value at the least distance.
  return reach_hi(nearest, steps);
}

double BeaconModel::reward_reach_least_lo(const State* xs, std::size_t n, int steps, int blind_action) const {
  const BeaconParams& p = *params_;
  const double t = static_cast<double>(steps);
  const double spread = t * motion_sigma_ * sparse::kNormalDrawBound;
  const Point2& a = p.actions[static_cast<std::size_t>(blind_action)];
  // The obstacles whose disc meets the union of the states' boxes, with room
  // to spare for rounding; the others meet no state's box and subtract
  // nothing, so each state's lo is the same without them.
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (std::size_t i = 0; i < n; ++i) {
    const BlindBox b = blind_box(xs[i], t, a, spread, p.goal);
    x0 = lesser(x0, b.cx), x1 = greater(x1, b.cx), y0 = lesser(y0, b.cy), y1 = greater(y1, b.cy);
  }
  std::array<std::uint8_t, kMaxObstacles> near{};
  std::size_t near_count = 0;
  for (std::size_t j = 0; j < p.obstacles.size(); ++j) {
    const Obstacle& o = p.obstacles[j];
    const double dx = at_least_zero(greater(x0 - spread - o.center.x, o.center.x - (x1 + spread)));
    const double dy = at_least_zero(greater(y0 - spread - o.center.y, o.center.y - (y1 + spread)));
    if (within(dx, dy, o.radius * (1.0 + 1e-6))) near[near_count++] = static_cast<std::uint8_t>(j);
  }
  double lo = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const BlindBox b = blind_box(xs[i], t, a, spread, p.goal);
    // A floor under this state's lo without its hypot: the root of the
    // squares, enlarged past their rounding, is at least the hypot, and the
    // goal term and the subtractions are monotone. A state whose floor is not
    // below the least so far cannot lower it.
    const double far = std::sqrt(b.fx * b.fx + b.fy * b.fy) * (1.0 + 1e-12);
    if (minus_penalties(goal_term(far), b.cx, b.cy, spread, near.data(), near_count) >= lo) continue;
    const double v = minus_penalties(goal_term(std::hypot(b.fx, b.fy)), b.cx, b.cy, spread, near.data(), near_count);
    lo = v < lo ? v : lo;
  }
  return lo;
}

}  // namespace sextant::beacon
