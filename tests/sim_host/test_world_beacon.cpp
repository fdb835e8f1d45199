// The simulated world: ground truth moves by the motion model, readings come
// from the truth with the scenario's noise law, collisions and the goal are
// detected; and the particle filter tracks the truth in the default scenario.
#include <doctest/doctest.h>

#include <cmath>

#include "alloc_guard.hpp"
#include "sextant/beacon/host/world.hpp"
#include "sextant/beacon/scenario.hpp"
#include "sextant/sparse/particle_filter.hpp"

using namespace sextant;
using beacon::Point2;

TEST_CASE("the world is deterministic for a seed and moves by the action") {
  const beacon::Scenario m = beacon::default_scenario();
  beacon::host::BeaconWorld w1(m, 3), w2(m, 3), w3(m, 4);
  const beacon::host::WorldStep a = w1.apply(0), b = w2.apply(0), c = w3.apply(0);
  CHECK(a.position.x == doctest::Approx(b.position.x).epsilon(1e-15));
  CHECK(a.reading.y == doctest::Approx(b.reading.y).epsilon(1e-15));
  CHECK_FALSE(std::fabs(a.position.x - c.position.x) < 1e-12);
  CHECK(std::fabs(a.position.x - (m.true_start.x + 1.0)) < 0.5);  // action 0 is (1, 0), sigma 0.1
  CHECK(std::fabs(a.position.y - m.true_start.y) < 0.5);
}

TEST_CASE("motion and reading noise have the scenario's variances") {
  beacon::Scenario m = beacon::default_scenario();
  m.model.beacons.clear();
  (void)m.model.beacons.push_back({0.0, 0.0});
  m.model.noise_law = beacon::NoiseLaw::grows_with_distance;
  m.model.noise_base_var = 0.01;
  m.true_start = {3.0, 0.0};  // after action (1, 0): distance ~4 from the beacon -> var 0.04
  double sum_motion = 0.0, sum_motion_sq = 0.0, sum_read = 0.0, sum_read_sq = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    beacon::host::BeaconWorld w(m, static_cast<std::uint64_t>(i) + 1);
    const beacon::host::WorldStep s = w.apply(0);
    const double dm = s.position.x - 4.0;
    const double dr = s.reading.x - s.position.x;  // beacon at the origin: reading = x + noise
    sum_motion += dm;
    sum_motion_sq += dm * dm;
    sum_read += dr;
    sum_read_sq += dr * dr;
  }
  CHECK(std::fabs(sum_motion / n) < 0.01);
  CHECK(sum_motion_sq / n == doctest::Approx(0.01).epsilon(0.1));
  CHECK(std::fabs(sum_read / n) < 0.02);
  CHECK(sum_read_sq / n == doctest::Approx(0.04).epsilon(0.1));
}

TEST_CASE("collisions and the goal are detected from the truth") {
  beacon::Scenario m = beacon::default_scenario();
  m.model.obstacles.clear();
  // Penalty 200: the goal term is at most 50 / 0.5 = 100 inside this disc, so the sum is negative.
  (void)m.model.obstacles.push_back({{1.0, 0.0}, 0.5, 200.0});
  m.true_start = {0.0, 0.0};
  m.model.goal = {2.0, 0.0};
  m.goal_radius = 0.5;
  beacon::host::BeaconWorld w(m, 9);
  const beacon::host::WorldStep s1 = w.apply(0);
  CHECK(s1.collided);
  CHECK_FALSE(s1.at_goal);
  const beacon::host::WorldStep s2 = w.apply(0);
  CHECK_FALSE(s2.collided);
  CHECK(s2.at_goal);
  CHECK(s2.reward < 0.0);  // the reward of the position it left: inside the obstacle
}

TEST_CASE("the particle filter tracks the truth in the default scenario") {
  const beacon::Scenario m = beacon::default_scenario();
  const beacon::BeaconModel model(m.model);
  beacon::host::BeaconWorld w(m, 21);
  sparse::ParticleBelief<Point2, 200> belief;
  REQUIRE(beacon::sample_initial_belief(m, 200, 5, belief) == Status::ok);
  const int actions[] = {0, 1, 0, 1, 0, 1, 0, 1};
  double total_error = 0.0;
  for (int step = 0; step < 8; ++step) {
    const beacon::host::WorldStep s = w.apply(actions[step]);
    sparse::FilterReport report;
    {
      test::AllocationGuard guard;
      report = sparse::filter_update(model, belief, actions[step], s.reading, 77, static_cast<std::uint32_t>(step));
      CHECK(guard.allocations() == 0);
    }
    CHECK(report.status == Status::ok);
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < belief.size(); ++i) {
      mx += belief.weight(i) * belief.state(i).x;
      my += belief.weight(i) * belief.state(i).y;
    }
    double spread_sq = 0.0;  // E ||x - mean||^2 under the belief
    for (std::size_t i = 0; i < belief.size(); ++i) {
      const double dx = belief.state(i).x - mx, dy = belief.state(i).y - my;
      spread_sq += belief.weight(i) * (dx * dx + dy * dy);
    }
    const double error = std::hypot(mx - s.position.x, my - s.position.y);
    CAPTURE(step);
    CAPTURE(error);
    CAPTURE(std::sqrt(spread_sq));
    // Consistent: the truth lies within 3 spreads of the mean (a 2-D Gaussian
    // exceeds that with probability e^-4.5 ~ 1%), and the belief is tight: the
    // reading's standard deviation is 0.1 * sqrt(max(1, d)) <= 0.25 here.
    CHECK(error * error < 9.0 * spread_sq);
    CHECK(spread_sq < 0.3 * 0.3);
    total_error += error;
  }
  CHECK(total_error / 8.0 < 0.25);  // tracks: the mean error over the run
}
