#include "core_ceilings.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

// Where SEXTANT_VECTOR_CLONES builds the kernels' AVX-512 clones (the same
// condition as base/vector_clones.hpp), the roofs use AVX-512 too.
#if defined(__x86_64__) && defined(__linux__) && defined(__GLIBC__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(SEXTANT_NO_VECTOR_CLONES)
#include <immintrin.h>
#define SEXTANT_AVX512_ROOFS 1
#endif

#include "io/cpu_clock.hpp"
#include "sextant/base/vector_clones.hpp"

namespace sextant::cli {

namespace {

// 64-byte vectors: one AVX-512 register, several narrower ones elsewhere.
using F64x8 = double __attribute__((vector_size(64)));
using U32x16 = std::uint32_t __attribute__((vector_size(64)));
using U64x8 = std::uint64_t __attribute__((vector_size(64)));

// Six independent chains per loop: more than latency / throughput of any of
// these operations on current cores, so the loop measures throughput.
constexpr long kIterations = 4'000'000;

// Element operations per nanosecond of `loop(iterations)`, which performs
// `ops_per_iteration` of them per iteration; best of `repeats`.
template <typename Loop>
double rate(Loop&& loop, double ops_per_iteration, int repeats, double& sink) {
  const double ns = io::best_cpu_seconds(repeats, [&] { sink += loop(kIterations); }) * 1e9;
  return ns > 0.0 ? ops_per_iteration * static_cast<double>(kIterations) / ns : 0.0;
}

// A chain of dependent integer adds, one per cycle on every core this runs on.
double clock_ghz(int repeats) {
#if defined(__x86_64__) || defined(__aarch64__)
  std::uint64_t x = 0;
  const auto chain = [&x] {
    for (long i = 0; i < kIterations * 10; ++i) {
#if defined(__x86_64__)
      asm volatile("add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0" : "+r"(x));
#else
      asm volatile("add %0, %0, #1\n\tadd %0, %0, #1\n\tadd %0, %0, #1\n\tadd %0, %0, #1\n\tadd %0, %0, #1" : "+r"(x));
#endif
    }
  };
  const double ns = io::best_cpu_seconds(repeats, chain) * 1e9;
  return ns > 0.0 ? 5.0 * static_cast<double>(kIterations) * 10.0 / ns : 0.0;
#else
  (void)repeats;
  return 0.0;
#endif
}

// The register width the batch kernels' clones run at on this CPU.
bool runs_avx512_clones() {
#if defined(SEXTANT_AVX512_ROOFS)
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

// Each loop keeps six independent vectors a0..a5 in registers and applies
// one operation to each per iteration (`expr`, in terms of v). They are six
// named variables, not an array, so that -O2 keeps them out of memory; the
// loops are macros, not a template taking the operation, so that each is
// compiled by its own clones.
#define SEXTANT_SIX_VECTORS(V, seed) \
  V a0 = V{} + (seed), a1 = a0 + 1, a2 = a0 + 2, a3 = a0 + 3, a4 = a0 + 4, a5 = a0 + 5
#define SEXTANT_ON_ONE(a, expr) \
  {                             \
    auto& v = a;                \
    v = (expr);                 \
  }
#define SEXTANT_ON_EACH(expr) \
  do {                        \
    SEXTANT_ON_ONE(a0, expr)  \
    SEXTANT_ON_ONE(a1, expr)  \
    SEXTANT_ON_ONE(a2, expr)  \
    SEXTANT_ON_ONE(a3, expr)  \
    SEXTANT_ON_ONE(a4, expr)  \
    SEXTANT_ON_ONE(a5, expr)  \
  } while (false)
// The sum of the last lanes: what keeps every chain's work alive.
#define SEXTANT_LAST_LANES() \
  static_cast<double>(a0[sizeof(a0) / sizeof(a0[0]) - 1] + a1[0] + a2[0] + a3[0] + a4[0] + a5[0])

SEXTANT_VECTOR_CLONES
double add_loop(long n, double seed) {
  SEXTANT_SIX_VECTORS(F64x8, seed);
  const F64x8 c = F64x8{} + 1e-9;
  for (long i = 0; i < n; ++i) SEXTANT_ON_EACH(v + c);
  return SEXTANT_LAST_LANES();
}

SEXTANT_VECTOR_CLONES
double mul_loop(long n, double seed) {
  SEXTANT_SIX_VECTORS(F64x8, seed);
  const F64x8 m = F64x8{} + (1.0 - 1e-9);
  for (long i = 0; i < n; ++i) SEXTANT_ON_EACH(v * m);
  return SEXTANT_LAST_LANES();
}

// a := c / a alternates between two values, so the divisions never reach
// zero or infinity; each is still a full division.
SEXTANT_VECTOR_CLONES
double div_loop(long n, double seed) {
  SEXTANT_SIX_VECTORS(F64x8, seed);
  const F64x8 c = F64x8{} + 3.0;
  for (long i = 0; i < n; ++i) SEXTANT_ON_EACH(c / v);
  return SEXTANT_LAST_LANES();
}

// On an x86-64 CPU with AVX-512, the square roots and the widening
// multiply come from intrinsics: vector types have no generic square root,
// and GCC writes a masked 64-bit multiply as vpmullq, where Philox's rounds
// get the cheaper vpmuludq. Elsewhere the same loops in portable form.
#if defined(SEXTANT_AVX512_ROOFS)
__attribute__((target("avx512f"))) double sqrt_loop_avx512(long n, double seed) {
  SEXTANT_SIX_VECTORS(F64x8, seed);
  const F64x8 c = F64x8{} + 2.0;
  for (long i = 0; i < n; ++i) SEXTANT_ON_EACH(F64x8(_mm512_maskz_sqrt_pd(0xFF, __m512d(v))) + c);
  return SEXTANT_LAST_LANES();
}
// A gather of eight table entries per instruction, where the compiler
// writes the portable loop below with one scalar load per element.
__attribute__((target("avx512f"))) void lookups_avx512(const double* table, const std::uint8_t* index, double* out) {
  for (std::size_t i = 0; i < 64; i += 8) {
    const __m512i at = _mm512_maskz_cvtepu8_epi64(0xFF, _mm_loadl_epi64(reinterpret_cast<const __m128i*>(index + i)));
    _mm512_storeu_pd(out + i, _mm512_mask_i64gather_pd(_mm512_setzero_pd(), 0xFF, at, table, 8));
  }
}
__attribute__((target("avx512f"))) double mul32_loop_avx512(long n, double seed) {
  SEXTANT_SIX_VECTORS(U64x8, static_cast<std::uint64_t>(seed * 1000.0));
  const __m512i m = _mm512_set1_epi64(0xD2511F53);
  for (long i = 0; i < n; ++i) SEXTANT_ON_EACH(U64x8(_mm512_maskz_mul_epu32(0xFF, __m512i(v), m)));
  return SEXTANT_LAST_LANES();
}
#endif

// x := sqrt(x) + 2 over 96 doubles in memory (twelve 512-bit chains): one
// square root, an add, a load and a store per element, the square roots by
// far the slowest.
SEXTANT_VECTOR_CLONES
double sqrt_loop(long n, double seed) {
  alignas(64) double x[96];
  for (int j = 0; j < 96; ++j) x[j] = seed + j;
  for (long i = 0; i < n; ++i) {
    for (double& v : x) v = __builtin_sqrt(v) + 2.0;
  }
  return x[95];
}

// a := (a << 1) ^ c: two logic operations per element.
SEXTANT_VECTOR_CLONES
double logic_loop(long n, double seed) {
  SEXTANT_SIX_VECTORS(U32x16, static_cast<std::uint32_t>(seed * 1000.0));
  const U32x16 c = U32x16{} + 0x9E3779B9u;
  for (long i = 0; i < n; ++i) SEXTANT_ON_EACH((v << 1) ^ c);
  return SEXTANT_LAST_LANES();
}

// a := (a mod 2^32) * M: Philox's 32 x 32 -> 64-bit product, as the
// compiler writes it from portable code.
SEXTANT_VECTOR_CLONES
double mul32_loop(long n, double seed) {
  SEXTANT_SIX_VECTORS(U64x8, static_cast<std::uint64_t>(seed * 1000.0));
  const U64x8 mask = U64x8{} + 0xFFFFFFFFull, m = U64x8{} + 0xD2511F53ull;
  for (long i = 0; i < n; ++i) SEXTANT_ON_EACH((v & mask) * m);
  return SEXTANT_LAST_LANES();
}

// out[i] = table[index[i]] over 64 indices, as the ziggurat reads its layer
// edges: one indexed read and one store per element.
SEXTANT_VECTOR_CLONES
void lookups(const double* table, const std::uint8_t* index, double* out) {
  for (std::size_t i = 0; i < 64; ++i) out[i] = table[index[i]];
}

}  // namespace

CoreCeilings measure_core_ceilings(int repeats) {
  CoreCeilings c;
  double sink = 0.0;
  const double seed = 1.0 + 1e-3 * static_cast<double>(repeats);  // not a compile-time constant
  c.clock_ghz = clock_ghz(repeats);
  const bool avx512 = runs_avx512_clones();
  c.vector_level = avx512 ? "x86-64-v4 (AVX-512, 8 doubles)" : "baseline";
  const double ghz = c.clock_ghz > 0.0 ? c.clock_ghz : 1.0;  // per ns when the clock is unknown
  const auto per_cycle = [&](double per_ns) { return per_ns / ghz; };
  c.f64_add = per_cycle(rate([&](long n) { return add_loop(n, seed); }, 48.0, repeats, sink));
  c.f64_mul = per_cycle(rate([&](long n) { return mul_loop(n, seed); }, 48.0, repeats, sink));
  c.f64_div = per_cycle(rate([&](long n) { return div_loop(n / 8, seed); }, 48.0 / 8.0, repeats, sink));
  c.u32_logic = per_cycle(rate([&](long n) { return logic_loop(n, seed); }, 6.0 * 16.0 * 2.0, repeats, sink));
  bool measured_avx512 = false;
#if defined(SEXTANT_AVX512_ROOFS)
  if (avx512) {
    c.f64_sqrt = per_cycle(rate([&](long n) { return sqrt_loop_avx512(n / 8, seed); }, 48.0 / 8.0, repeats, sink));
    c.u64_mul32 = per_cycle(rate([&](long n) { return mul32_loop_avx512(n, seed); }, 48.0, repeats, sink));
    measured_avx512 = true;
  }
#endif
  if (!measured_avx512) {
    c.f64_sqrt = per_cycle(rate([&](long n) { return sqrt_loop(n / 16, seed); }, 96.0 / 16.0, repeats, sink));
    c.u64_mul32 = per_cycle(rate([&](long n) { return mul32_loop(n, seed); }, 48.0, repeats, sink));
  }
  // The table, the indices and the outputs in one page, apart, so that no
  // store aliases a later load's address modulo 4 KiB. The rate still varies
  // between processes of one binary (0.54-0.94 per cycle on the project's
  // Zen 5 machine; docs/benchmarks.md), for a reason not found.
  struct alignas(4096) LookupPage {
    std::array<double, 257> table{};
    std::array<std::uint8_t, 64> index{};
    alignas(64) std::array<double, 64> out{};
  };
  static LookupPage page;
  std::array<double, 257>& table = page.table;
  std::array<std::uint8_t, 64>& index = page.index;
  std::array<double, 64>& out = page.out;
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = seed * static_cast<double>(i);
  std::uint32_t bits = 12345u;
  for (auto& x : index) x = static_cast<std::uint8_t>((bits = bits * 1664525u + 1013904223u) >> 24);
  const auto lookup_rate = [&](auto&& pass) {
    return per_cycle(rate(
        [&](long n) {
          for (long i = 0; i < n / 16; ++i) {
            pass(table.data(), index.data(), out.data());
            asm volatile("" ::: "memory");  // every pass reads and writes again
          }
          return out[0];
        },
        64.0 / 16.0, repeats, sink));
  };
  c.f64_lookup = lookup_rate(lookups);
#if defined(SEXTANT_AVX512_ROOFS)
  if (avx512) c.f64_lookup = std::max(c.f64_lookup, lookup_rate(lookups_avx512));
#endif
  asm volatile("" : : "m"(sink));  // keeps every loop's result alive
  return c;
}

}  // namespace sextant::cli
