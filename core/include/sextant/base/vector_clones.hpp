#pragma once
// SEXTANT_VECTOR_CLONES before a function definition builds it twice on an
// x86-64 Linux host: once for AVX-512 (x86-64-v4) and once for the baseline,
// and the loader picks the one the CPU runs (GCC's target_clones, an ifunc).
// For the few batch kernels the deepest level of the tree spends its time in.
//
// Why it cannot change a result: the clones compile the same source with
// -ffp-contract=off and without -ffast-math, so every floating-point operation
// is the same IEEE operation in the same order; wider registers only do
// several independent ones at once. Elsewhere (aarch64, the Cortex-M7, other
// hosts) the macro is empty. The v3 (AVX2) level is left out: in a scratch
// measurement of these loops (not kept) it was no faster than the baseline.
#if defined(__x86_64__) && defined(__linux__) && defined(__GLIBC__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(SEXTANT_NO_VECTOR_CLONES)
#define SEXTANT_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "default")))
#else
#define SEXTANT_VECTOR_CLONES
#endif
