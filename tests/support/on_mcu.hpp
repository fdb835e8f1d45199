#pragma once
// Test cases too big for the Cortex-M7 test board (qemu mps2-an500: 4 MiB of
// RAM, of which the test binary's heap is what .data/.bss and the stack
// leave) say so in code, with the reason:
//   TEST_CASE("name" * SEXTANT_SKIP_ON_MCU("what does not fit"))
// On the M7 build (SEXTANT_TEST_ON_MCU, set by the board's test runtime)
// doctest skips them and counts them as skipped; everywhere else they run.
// The reason is attached as the case's doctest description.
#include <doctest/doctest.h>

#if defined(SEXTANT_TEST_ON_MCU)
#define SEXTANT_SKIP_ON_MCU(reason) doctest::skip(true) * doctest::description("skipped on the MCU: " reason)
#else
#define SEXTANT_SKIP_ON_MCU(reason) doctest::skip(false) * doctest::description("skipped on the MCU: " reason)
#endif
