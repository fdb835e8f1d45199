#pragma once
// A beacon navigation mission: the model plus what the closed loop needs
// (initial belief, true start, number of steps, goal radius), and the
// built-in default scenario (the paper gives no positions; ours is designed so
// that the mission reaches the goal in about 10 steps, with obstacles on the
// direct routes and a beacon near them that makes localising worthwhile).
#include <cstdint>

#include "sextant/beacon/beacon_model.hpp"
#include "sextant/sparse/particle_belief.hpp"

namespace sextant::beacon {

struct Scenario {
  BeaconParams model;
  Point2 initial_mean{};
  double initial_cov[2][2] = {{0.0, 0.0}, {0.0, 0.0}};  // symmetric positive definite
  Point2 true_start{};
  int steps = 10;
  double goal_radius = 0.5;  // success: the true position within this distance of the goal
};

Scenario default_scenario();

// Checks the model and the mission fields; invalid_argument on the first violation.
Status validate(const Scenario& mission);

// n particles drawn from N(initial_mean, initial_cov) (Cholesky of the 2x2
// covariance), equally weighted; draws from (seed, Purpose::filter).
template <std::size_t N>
Status sample_initial_belief(const Scenario& m, std::size_t n, std::uint64_t seed,
                             sparse::ParticleBelief<Point2, N>& belief);

// The 2x2 Cholesky factor L (lower) of the covariance; false if not positive definite.
bool cholesky2(const double cov[2][2], double l[2][2]);

}  // namespace sextant::beacon

#include "sextant/sparse/draws.hpp"

namespace sextant::beacon {

template <std::size_t N>
Status sample_initial_belief(const Scenario& m, std::size_t n, std::uint64_t seed,
                             sparse::ParticleBelief<Point2, N>& belief) {
  double l[2][2];
  if (n == 0 || n > N || !cholesky2(m.initial_cov, l)) return Status::invalid_argument;
  const RandomStream stream(seed, 0x1417ull, Purpose::filter);
  return belief.assign_drawn(n, [&](std::size_t i) {
    const sparse::NormalPair e = sparse::normal_pair(stream, static_cast<std::uint32_t>(i));
    return Point2{m.initial_mean.x + l[0][0] * e.first, m.initial_mean.y + l[1][0] * e.first + l[1][1] * e.second};
  });
}

}  // namespace sextant::beacon
