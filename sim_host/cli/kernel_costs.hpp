#pragma once
// The cost of the deepest level's kernels in isolation: what every sparse
// session pays 2 million (Gaussian steps) and 8 million (rewards) times at
// d = 3, C = N = 50, |A| = 4 on the beacon mission. `sextant bench sparse`
// prints them before its sessions; `sextant bench kernels` sets them against
// the core's ceilings (core_ceilings.hpp).
#include "sextant/beacon/beacon_model.hpp"

namespace sextant::cli {

// Nanoseconds per call (per element for the batches), best of `repeats`.
struct KernelCosts {
  double philox_block_ns = 0.0;             // RandomStream::block, one at a time
  double philox_block_batched_ns = 0.0;     // sparse::philox_blocks, batches of 50
  double gaussian_step_ns = 0.0;            // BeaconModel::draw_noise: a block and two ziggurat draws
  double gaussian_step_batched_ns = 0.0;    // BeaconModel::draw_noises, batches of 50 (as a node draws them)
  double beacon_reward_ns = 0.0;            // BeaconModel::rewards, batches of 50 states
  double beacon_successor_reward_ns = 0.0;  // BeaconModel::successor_rewards, batches of 50 (the deepest level's)
};

KernelCosts measure_kernel_costs(const beacon::BeaconModel& model, int repeats);

}  // namespace sextant::cli
