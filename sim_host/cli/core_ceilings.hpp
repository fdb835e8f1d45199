#pragma once
// What one core of this machine can do at most, measured: the roofs of the
// roofline estimate of `sextant bench kernels` (docs/benchmarks.md, "The
// leaf work against this CPU's limit").
//
// Each rate comes from a loop of independent operations of one kind on
// registers (no memory traffic, no dependency chain longer than the number
// of chains can hide), compiled like the batch kernels: SEXTANT_VECTOR_CLONES,
// so on an x86-64 Linux host the AVX-512 clone where the CPU has it, and the
// baseline elsewhere. A rate is element operations per cycle: a 512-bit add
// of 8 doubles counts 8.
#include <string>

namespace sextant::cli {

struct CoreCeilings {
  double clock_ghz = 0.0;    // from a chain of dependent integer adds (0: not measured on this architecture)
  std::string vector_level;  // the clone the loader picked ("x86-64-v4", "baseline")
  // Element operations per cycle.
  double f64_add = 0.0;
  double f64_mul = 0.0;
  double f64_div = 0.0;
  double f64_sqrt = 0.0;
  double u32_logic = 0.0;   // shifts and xors on 32-bit lanes
  double u64_mul32 = 0.0;   // 32 x 32 -> 64-bit products (Philox's multiply)
  double f64_lookup = 0.0;  // a double read from a 257-entry table at a data-dependent index
};

// Measures every rate on the calling thread (about 0.5 s); best of `repeats`.
CoreCeilings measure_core_ceilings(int repeats);

}  // namespace sextant::cli
