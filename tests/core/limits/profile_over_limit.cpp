// Compiled (never built) by the core_profile_limit_* tests of
// tests/core/CMakeLists.txt: the planners instantiated with a profile whose
// capacities come from the command line (-DSPARSE_PARTICLES=... etc.). One
// capacity past its limit must stop the compilation with the limit named;
// every capacity at its limit must compile.
#include <cstddef>

#include "sextant/pomdp/exact_adaptive.hpp"
#include "sextant/pomdp/tabular_generative.hpp"
#include "sextant/sparse/adaptive_planner.hpp"

#ifndef SPARSE_PARTICLES
#define SPARSE_PARTICLES 8
#endif
#ifndef SPARSE_ACTIONS
#define SPARSE_ACTIONS 2
#endif
#ifndef SPARSE_DEPTH
#define SPARSE_DEPTH 3
#endif
#ifndef SPARSE_STORED_DEPTH
#define SPARSE_STORED_DEPTH 2
#endif
#ifndef EXACT_ACTIONS
#define EXACT_ACTIONS 2
#endif
#ifndef EXACT_DEPTH
#define EXACT_DEPTH 3
#endif

struct SparseProfile {
  static constexpr int kMaxDepth = SPARSE_DEPTH;
  static constexpr int kMaxActions = SPARSE_ACTIONS;
  static constexpr int kMaxObsSamples = 4;
  static constexpr std::size_t kMaxParticles = SPARSE_PARTICLES;
  static constexpr int kMaxStoredDepth = SPARSE_STORED_DEPTH;
  static constexpr std::size_t kMaxPoolNodes = 64;
  static constexpr int kMaxIterations = 10;
};

struct ExactProfile {
  static constexpr int kMaxStates = 4;
  static constexpr int kMaxActions = EXACT_ACTIONS;
  static constexpr int kMaxDepth = EXACT_DEPTH;
  static constexpr std::size_t kMaxPosteriorNodes = 64;
  static constexpr std::size_t kMaxPropagatedNodes = 64;
  static constexpr int kMaxSwitchPerIteration = 4;
};

template class sextant::sparse::AdaptiveSparsePlanner<sextant::TabularGenerative, SparseProfile>;
template class sextant::sparse::FullSparsePlanner<sextant::TabularGenerative, SparseProfile>;
template class sextant::exact::AdaptiveExactPlanner<ExactProfile>;

// A firmware profile's settings against its capacities (-DFIRMWARE_ACTIONS,
// -DFIRMWARE_FILTER_PARTICLES): the MCU firmware with one of them changed.
#if defined(FIRMWARE_ACTIONS) || defined(FIRMWARE_FILTER_PARTICLES)
#include "sextant/beacon/firmware_profiles.hpp"
#ifndef FIRMWARE_ACTIONS
#define FIRMWARE_ACTIONS 4
#endif
#ifndef FIRMWARE_FILTER_PARTICLES
#define FIRMWARE_FILTER_PARTICLES 32
#endif
struct FirmwareProfile : sextant::sparse::McuProfile {
  static constexpr int kMaxActions = FIRMWARE_ACTIONS;
};
struct Firmware : sextant::beacon::McuFirmware {
  using Profile = FirmwareProfile;
  static constexpr sextant::firmware::MissionConfig config() {
    sextant::firmware::MissionConfig c = McuFirmware::config();
    c.filter_particles = FIRMWARE_FILTER_PARTICLES;
    return c;
  }
};
static_assert(sextant::firmware::settings_fit<Firmware>());
#endif
