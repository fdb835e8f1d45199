#include "sextant/sparse/draws.hpp"

#include <array>
#include <bit>

#include "sextant/base/vector_clones.hpp"

namespace sextant::sparse {

namespace {

constexpr std::size_t kBatch = 64;

// Philox4x32-10 (as philox::philox4x32_10) of the counters
// (key lo, key hi, first + i, purpose) for i < n <= kBatch, one lane per i
// (structure of arrays, so the rounds run on vectors): word w of block i in
// words[w][i].
using Lanes = std::array<std::array<std::uint32_t, kBatch>, 4>;

SEXTANT_VECTOR_CLONES
void philox_lanes(const RandomStream& stream, std::uint32_t first, std::size_t n, Lanes& words) {
  constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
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
  for (int round = 0; round < 10; ++round) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t p0 = static_cast<std::uint64_t>(kM0) * c0[i];
      const std::uint64_t p1 = static_cast<std::uint64_t>(kM1) * c2[i];
      const std::uint32_t next0 = static_cast<std::uint32_t>(p1 >> 32) ^ c1[i] ^ k0;
      const std::uint32_t next2 = static_cast<std::uint32_t>(p0 >> 32) ^ c3[i] ^ k1;
      c1[i] = static_cast<std::uint32_t>(p1);
      c3[i] = static_cast<std::uint32_t>(p0);
      c0[i] = next0;
      c2[i] = next2;
    }
    k0 += kW0;
    k1 += kW1;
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

// The ziggurat's rectangle test (ziggurat::normal's fast path) of both words
// of n blocks: out[i] holds the draws when inside, and outside[i] says which
// were not (bit 0: lo, bit 1: hi). No branches, so it vectorises.
inline double rectangle_draw(std::uint64_t bits, std::uint8_t& outside) {
  const std::size_t layer = static_cast<std::size_t>(bits & 0xFFu);
  const double x = ziggurat::unit(bits) * ziggurat::kTables.x[layer];
  outside = x < ziggurat::kTables.x[layer + 1] ? 0 : 1;
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) ^ ((bits & 0x100u) << 55));
}

SEXTANT_VECTOR_CLONES
void rectangle_draws(const std::uint64_t* lo, const std::uint64_t* hi, std::size_t n, NormalPair* out,
                     std::uint8_t* outside) {
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t miss_lo = 0, miss_hi = 0;
    out[i].first = rectangle_draw(lo[i], miss_lo);
    out[i].second = rectangle_draw(hi[i], miss_hi);
    outside[i] = static_cast<std::uint8_t>(miss_lo | (miss_hi << 1));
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
