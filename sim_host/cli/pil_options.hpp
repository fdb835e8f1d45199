#pragma once
// What `sextant pil` passes to a problem whose world is its model
// (model_pil.hpp): where the image runs, and the mission's settings.
#include <cstdint>
#include <string>

namespace sextant::cli {

struct PilOptions {
  std::string target;         // mps2-an500, aarch64 or native
  std::string firmware_path;  // --firmware; empty: the build's image of the problem's application
  int steps = 10;             // cycles at most
  std::uint64_t seed = 1;
  double timeout_s = 120.0;          // the longest wait for one answer of the image
  std::uint64_t plan_budget_us = 0;  // sent with the hello; 0: the image's profile's own
  bool json = false;
};

}  // namespace sextant::cli
