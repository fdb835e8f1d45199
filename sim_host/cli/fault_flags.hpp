#pragma once
// The fault-injection flags of `run` and `pil` (--dropout, --outliers, --nan,
// --stuck, --delay, --delay-steps), parsed into the beacon world's overrides.
#include <CLI/CLI.hpp>

#include "sextant/beacon/host/faults.hpp"

namespace sextant::cli {

void add_fault_flags(CLI::App& app, beacon::host::FaultFlags& flags);

}  // namespace sextant::cli
