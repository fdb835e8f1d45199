#pragma once
// Counter-based random numbers: every draw is a pure function of
// (seed, key, purpose, index), computed by Philox4x32-10 (Salmon et al.,
// "Parallel random numbers: as easy as 1, 2, 3", SC 2011). There is no hidden
// state, so a planner can regenerate any subtree instead of storing it, and the
// values of a node never depend on the order in which nodes were evaluated
// (docs/algorithm.md section 6, "common random numbers").
#include <array>
#include <cstdint>

#include "sextant/base/ziggurat.hpp"

namespace sextant {

// What a draw is for. Distinct purposes at the same node give independent
// streams. New purposes are appended; never renumber (it changes every result).
enum class Purpose : std::uint32_t {
  generic = 0,
  transition = 1,
  observation = 2,
  particle_pick = 3,
  resample = 4,
  topology = 5,
  problem = 6,  // generating random problems
  world = 7,    // the simulated world (ground truth, sensor noise, faults)
  filter = 8,   // the robot's particle filter
  rollout = 9,  // the focused planner's blind rollouts (its deadline estimate)
};

namespace philox {

using Block = std::array<std::uint32_t, 4>;

// The round multipliers and the Weyl key increments of Philox4x32.
inline constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
inline constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
inline constexpr int kRounds = 10;

constexpr void mulhilo(std::uint32_t a, std::uint32_t b, std::uint32_t& hi, std::uint32_t& lo) {
  const std::uint64_t product = static_cast<std::uint64_t>(a) * b;
  hi = static_cast<std::uint32_t>(product >> 32);
  lo = static_cast<std::uint32_t>(product);
}

// Philox4x32 with 10 rounds: the variant that passes BigCrush.
constexpr Block philox4x32_10(Block counter, std::uint32_t k0, std::uint32_t k1) {
  for (int round = 0; round < kRounds; ++round) {
    std::uint32_t hi0 = 0, lo0 = 0, hi1 = 0, lo1 = 0;
    mulhilo(kM0, counter[0], hi0, lo0);
    mulhilo(kM1, counter[2], hi1, lo1);
    counter = {hi1 ^ counter[1] ^ k0, lo1, hi0 ^ counter[3] ^ k1, lo0};
    k0 += kW0;
    k1 += kW1;
  }
  return counter;
}

}  // namespace philox

// SplitMix64's finaliser: a bijective 64-bit mixer, used to derive keys.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The key of a tree node's child: derived from the parent's key and the
// (action, child) pair that leads to it, so a node's key names its path.
constexpr std::uint64_t child_key(std::uint64_t parent, std::uint32_t action, std::uint32_t child) {
  const std::uint64_t edge = (static_cast<std::uint64_t>(action) << 32) | child;
  return mix64(parent ^ mix64(edge + 0x632BE59BD9B4E019ull));
}

// The keys of the belief trees' roots, one per planner family. Every other
// node's key is derived from its root's (child_key) and every draw at a node
// from the node's key, so a root key fixes every seeded result of its
// planners: the sparse planners' every draw, the exact planner's random
// initial topologies. The two families were given different values, and
// one value for both would change the results of one family for every seed,
// so they stay two constants, defined here together.
inline constexpr std::uint64_t kSparseRootKey = 0x5EA7A17ull;
inline constexpr std::uint64_t kExactRootKey = 0x5E97A7700D5EEDull;

// One stream: fixed (seed, key, purpose); draws are indexed.
class RandomStream {
 public:
  constexpr RandomStream(std::uint64_t seed, std::uint64_t key, Purpose purpose)
      : seed_(seed), key_(key), purpose_(static_cast<std::uint32_t>(purpose)) {}

  // 128 random bits for draw `index`.
  constexpr philox::Block block(std::uint32_t index) const {
    const philox::Block counter = {static_cast<std::uint32_t>(key_), static_cast<std::uint32_t>(key_ >> 32), index,
                                   purpose_};
    return philox::philox4x32_10(counter, static_cast<std::uint32_t>(seed_), static_cast<std::uint32_t>(seed_ >> 32));
  }

  constexpr std::uint64_t bits64(std::uint32_t index) const {
    const philox::Block b = block(index);
    return (static_cast<std::uint64_t>(b[1]) << 32) | b[0];
  }

  // Uniform on [0, 1), 53 random bits.
  constexpr double uniform(std::uint32_t index) const { return to_unit(bits64(index)); }

  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias < n / 2^64).
  constexpr std::uint32_t below(std::uint32_t index, std::uint32_t n) const {
    const std::uint64_t r = bits64(index) >> 32;
    return static_cast<std::uint32_t>((r * n) >> 32);
  }

  // Standard normal by the ziggurat method from bits64(index) (the first of
  // normal_pair(index)); the rare draws that need more bits take them from a
  // sub-stream of this index, so draws of different indices stay independent.
  constexpr double normal(std::uint32_t index) const { return normal_from_bits(bits64(index), index, 0); }

  // Two independent standard normals from one block (a 2-D Gaussian step).
  constexpr std::array<double, 2> normal_pair(std::uint32_t index) const {
    const philox::Block b = block(index);
    return {normal_from_bits((static_cast<std::uint64_t>(b[1]) << 32) | b[0], index, 0),
            normal_from_bits((static_cast<std::uint64_t>(b[3]) << 32) | b[2], index, 1)};
  }

  // A sub-stream, e.g. per particle, with its own independent draws.
  constexpr RandomStream derive(std::uint32_t a, std::uint32_t b) const {
    return RandomStream(seed_, child_key(key_, a, b), static_cast<Purpose>(purpose_));
  }

  constexpr std::uint64_t seed() const { return seed_; }
  constexpr std::uint64_t key() const { return key_; }
  constexpr std::uint32_t purpose() const { return purpose_; }

  // The normal of 64-bit word `lane` (0: bits 0-63, 1: bits 64-127) of block
  // `index`: what normal_pair(index)[lane] returns. Public for the batch
  // draws (sparse/draws.hpp), which compute the blocks themselves.
  constexpr double normal_from_bits(std::uint64_t bits, std::uint32_t index, std::uint32_t lane) const {
    std::uint32_t next = 0;
    return ziggurat::normal(bits, [&] { return derive(index, 0x5A160000u + lane).bits64(next++); });
  }

 private:
  static constexpr double to_unit(std::uint64_t bits) {
    return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);  // 2^-53
  }

  std::uint64_t seed_;
  std::uint64_t key_;
  std::uint32_t purpose_;
};

}  // namespace sextant
