#include "sextant/sparse/draws.hpp"

#include <array>

#include "sextant/base/vector_clones.hpp"

namespace sextant::sparse {

namespace {

constexpr std::size_t kBatch = 64;

// Philox4x32-10 (philox::philox4x32_10) of RandomStream::block's counters
// (key lo, key hi, first + i, purpose) for i < n <= kBatch, one lane per i
// (structure of arrays, so the rounds run on vectors): word w of block i in
// words[w][i].
using Lanes = std::array<std::array<std::uint32_t, kBatch>, 4>;

SEXTANT_VECTOR_CLONES
void philox_lanes(const RandomStream& stream, std::uint32_t first, std::size_t n, Lanes& words) {
  std::array<std::uint32_t, kBatch>& c0 = words[0];
  std::array<std::uint32_t, kBatch>& c1 = words[1];
  std::array<std::uint32_t, kBatch>& c2 = words[2];
  std::array<std::uint32_t, kBatch>& c3 = words[3];
  const std::uint64_t key = stream.key();
  for (std::size_t i = 0; i < n; ++i) {
    c0[i] = static_cast<std::uint32_t>(key);
    c1[i] = static_cast<std::uint32_t>(key >> 32);
    c2[i] = first + static_cast<std::uint32_t>(i);
    c3[i] = stream.purpose();
  }
  std::uint32_t k0 = static_cast<std::uint32_t>(stream.seed());
  std::uint32_t k1 = static_cast<std::uint32_t>(stream.seed() >> 32);
  for (int round = 0; round < philox::kRounds; ++round) {
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t hi0 = 0, lo0 = 0, hi1 = 0, lo1 = 0;
      philox::mulhilo(philox::kM0, c0[i], hi0, lo0);
      philox::mulhilo(philox::kM1, c2[i], hi1, lo1);
      c0[i] = hi1 ^ c1[i] ^ k0;
      c1[i] = lo1;
      c2[i] = hi0 ^ c3[i] ^ k1;
      c3[i] = lo0;
    }
    k0 += philox::kW0;
    k1 += philox::kW1;
  }
}

// The two 64-bit words of each block: lo[i] = bits 0-63, hi[i] = bits 64-127.
SEXTANT_VECTOR_CLONES
void philox_words(const RandomStream& stream, std::uint32_t first, std::size_t n, std::uint64_t* lo,
                  std::uint64_t* hi) {
  alignas(64) Lanes words{};
  philox_lanes(stream, first, n, words);
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = (static_cast<std::uint64_t>(words[1][i]) << 32) | words[0][i];
    hi[i] = (static_cast<std::uint64_t>(words[3][i]) << 32) | words[2][i];
  }
}

// The ziggurat's rectangle test (ziggurat::rectangle_draw) of both words of
// n blocks: out[i] holds the draws when inside, and outside[i] says which
// were not (bit 0: lo, bit 1: hi). No branches, so it vectorises.
SEXTANT_VECTOR_CLONES
void rectangle_draws(const std::uint64_t* lo, const std::uint64_t* hi, std::size_t n, NormalPair* out,
                     std::uint8_t* outside) {
  for (std::size_t i = 0; i < n; ++i) {
    bool inside_lo = false, inside_hi = false;
    out[i].first = ziggurat::rectangle_draw(lo[i], inside_lo);
    out[i].second = ziggurat::rectangle_draw(hi[i], inside_hi);
    outside[i] = static_cast<std::uint8_t>((inside_lo ? 0u : 1u) | (inside_hi ? 0u : 2u));
  }
}

}  // namespace

void normal_pairs(const RandomStream& stream, std::size_t count, NormalPair* out) {
  alignas(64) std::array<std::uint64_t, kBatch> lo{}, hi{};
  std::array<std::uint8_t, kBatch> outside{};
  for (std::size_t start = 0; start < count; start += kBatch) {
    const std::size_t n = count - start < kBatch ? count - start : kBatch;
    const std::uint32_t first = static_cast<std::uint32_t>(start);
    philox_words(stream, first, n, lo.data(), hi.data());
    rectangle_draws(lo.data(), hi.data(), n, out + start, outside.data());
    for (std::size_t i = 0; i < n; ++i) {
      if (outside[i] == 0) continue;  // ~98% of blocks
      const std::uint32_t index = first + static_cast<std::uint32_t>(i);
      if ((outside[i] & 1u) != 0) out[start + i].first = stream.normal_from_bits(lo[i], index, 0);
      if ((outside[i] & 2u) != 0) out[start + i].second = stream.normal_from_bits(hi[i], index, 1);
    }
  }
}

void philox_blocks(const RandomStream& stream, std::size_t count, philox::Block* out) {
  alignas(64) Lanes words{};
  for (std::size_t start = 0; start < count; start += kBatch) {
    const std::size_t n = count - start < kBatch ? count - start : kBatch;
    philox_lanes(stream, static_cast<std::uint32_t>(start), n, words);
    for (std::size_t i = 0; i < n; ++i) out[start + i] = {words[0][i], words[1][i], words[2][i], words[3][i]};
  }
}

}  // namespace sextant::sparse
