#include "kernel_costs.hpp"

#include <array>
#include <cstdint>

#include "io/cpu_clock.hpp"
#include "sextant/base/random.hpp"
#include "sextant/sparse/draws.hpp"

namespace sextant::cli {

KernelCosts measure_kernel_costs(const beacon::BeaconModel& model, int repeats) {
  constexpr int kCalls = 200000;
  constexpr std::size_t kBatch = 50;  // N = C = 50: a node's draws, an action's successor rewards
  constexpr int kBatches = kCalls / static_cast<int>(kBatch);
  const RandomStream stream(1, 2, Purpose::transition);
  double sink = 0.0;
  const auto best_ns = [&](auto&& body) { return io::best_cpu_seconds(repeats, body) * 1e9 / kCalls; };
  // A new stream per batch, as every node has its own.
  const auto batch_stream = [](int i) {
    return RandomStream(1, 2 + static_cast<std::uint64_t>(i), Purpose::transition);
  };

  KernelCosts k;
  k.philox_block_ns = best_ns([&] {
    for (int i = 0; i < kCalls; ++i) sink += stream.block(static_cast<std::uint32_t>(i))[0];
  });
  std::array<philox::Block, kBatch> blocks{};
  k.philox_block_batched_ns = best_ns([&] {
    for (int i = 0; i < kBatches; ++i) {
      sparse::philox_blocks(batch_stream(i), blocks.size(), blocks.data());
      sink += blocks[0][0];
    }
  });
  k.gaussian_step_ns = best_ns([&] {
    for (int i = 0; i < kCalls; ++i) sink += model.draw_noise(stream, static_cast<std::uint32_t>(i)).first;
  });
  std::array<sparse::NormalPair, kBatch> noises{};
  k.gaussian_step_batched_ns = best_ns([&] {
    for (int i = 0; i < kBatches; ++i) {
      model.draw_noises(batch_stream(i), noises.size(), noises.data());
      sink += noises[0].first;
    }
  });
  std::array<beacon::Point2, kBatch> states{};
  std::array<double, kBatch> rewards{};
  for (std::size_t i = 0; i < states.size(); ++i) {
    states[i] = {0.1 * static_cast<double>(i), 0.1 * static_cast<double>(i % 7)};
  }
  k.beacon_reward_ns = best_ns([&] {
    for (int i = 0; i < kBatches; ++i) {
      states[static_cast<std::size_t>(i) % kBatch].x += 1e-9;  // new inputs each call
      model.rewards(states.data(), states.size(), rewards.data());
      sink += rewards[0];
    }
  });
  model.draw_noises(stream, noises.size(), noises.data());
  k.beacon_successor_reward_ns = best_ns([&] {
    for (int i = 0; i < kBatches; ++i) {
      states[0].x += 1e-9;  // a new parent state each call
      model.successor_rewards(states[0], i % model.num_actions(), noises.data(), noises.size(), rewards.data());
      sink += rewards[0];
    }
  });
  asm volatile("" : : "m"(sink));  // keeps every loop's result alive
  return k;
}

}  // namespace sextant::cli
