#pragma once
// What `sextant plan`, `sextant run` and `sextant bench sparse` share: the
// planner options of docs/cli.md, the host deadline and clock, the planners
// (allocated once, before planning) and the JSON of a result.
#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "sextant/base/deadline.hpp"
#include "sextant/beacon/beacon_model.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"

namespace sextant::cli {

struct SparseCliOptions {
  std::string planner = "adaptive";
  int depth = 3;
  int obs_samples = 50;
  int particles = 50;
  std::string strategy = "gap";
  double initial_original_fraction = -1.0;  // < 0: the strategy's default (random 0.15, gap 0)
  int initial_original_depth = -1;          // < 0: 1 for gap without an explicit fraction, else 0
  int switch_per_iteration = 5;
  std::string lb_rule = "certified";
  int max_iterations = 1000;
  double deadline_ms = 0.0;  // 0: none
  std::uint64_t seed = 1;
  int stored_depth = 0;
  bool leaf_expectation = false;
  // Worker threads of the planners (0: every core of the machine; 1: the
  // serial planners). The results are the same for every count.
  int threads = 0;
  bool json = false;
};

// --threads as a count: 0 becomes all cores.
std::size_t thread_count(const SparseCliOptions& o);
// Registers --threads (its range) on `app`, for commands without the other planner options.
void add_threads_option(CLI::App& app, int& threads);

// Registers the planner options (with their ranges) on `app`.
void add_planner_options(CLI::App& app, SparseCliOptions& o, bool planner_required);
sparse::SparseParams to_params(const SparseCliOptions& o);

using Profile = sparse::DefaultProfile;
using SparseResult = sparse::SparseResult<Profile::kMaxActions>;

// The flags --obs-samples and --particles are range-checked when parsed only
// against what any planner profile can hold (kFlagMaxObsSamples,
// kFlagMaxParticles): each problem's profile sets its own capacities
// (RockSample's holds far more observation samples than the default one), so
// the commands check them with check_fits once the problem is known, before
// anything is sized by them.
inline constexpr int kFlagMaxObsSamples = 1000000;
inline constexpr int kFlagMaxParticles = static_cast<int>(sparse::kPickParticleLimit);

// What a planner profile holds of --obs-samples and --particles (listed by
// `sextant problems`).
struct ProfileCapacity {
  std::string_view profile;
  int obs_samples;
  int particles;
};
template <typename P>
constexpr ProfileCapacity capacity_of() {
  return {P::kName, P::kMaxObsSamples, static_cast<int>(P::kMaxParticles)};
}

// UsageError naming the flag, its limit, `problem` and the profile when C or
// N (a value <= 0: the problem's own setting) exceeds what `cap` holds.
void check_fits(const ProfileCapacity& cap, int obs_samples, int particles, std::string_view problem);

// A deadline on the steady clock.
class SteadyDeadline final : public Deadline {
 public:
  explicit SteadyDeadline(double milliseconds);
  [[nodiscard]] bool expired() const override;

 private:
  std::chrono::steady_clock::time_point end_;
  bool never_;
};

// Seconds since construction, per adaptive iteration.
struct IterationClock final : IterationObserver {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::vector<double> times;
  void on_iteration(const IterationReport& report) override;
  IterationObserver* observer() { return this; }
  double elapsed() const;
};

// docs/cli.md's JSON for a full or adaptive result (plus outcome and guarantee
// keys), for a profile of A actions (instantiated for the default profile and
// for 16 actions, RockSample's profile).
template <int A>
nlohmann::json result_json_for(const std::string& planner, const sparse::SparseResult<A>& r,
                               std::span<const sparse::IterationRecord<A>> iterations,
                               const std::vector<double>& iteration_times, double time_s,
                               const sparse::SparseParams& params);
// The readable form of the same.
template <int A>
std::string result_text_for(const std::string& planner, const sparse::SparseResult<A>& r,
                            std::span<const sparse::IterationRecord<A>> iterations,
                            const std::vector<double>& iteration_times, double time_s,
                            const sparse::SparseParams& params);

// The same for the default profile.
inline nlohmann::json result_json(const std::string& planner, const SparseResult& r,
                                  std::span<const sparse::IterationRecord<Profile::kMaxActions>> iterations,
                                  const std::vector<double>& iteration_times, double time_s,
                                  const sparse::SparseParams& params) {
  return result_json_for<Profile::kMaxActions>(planner, r, iterations, iteration_times, time_s, params);
}
inline std::string result_text(const std::string& planner, const SparseResult& r,
                               std::span<const sparse::IterationRecord<Profile::kMaxActions>> iterations,
                               const std::vector<double>& iteration_times, double time_s,
                               const sparse::SparseParams& params) {
  return result_text_for<Profile::kMaxActions>(planner, r, iterations, iteration_times, time_s, params);
}

}  // namespace sextant::cli
