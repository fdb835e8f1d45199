#pragma once
// `sextant bench exact --threads 1,2,...`: the wall-clock time of each planner
// per thread count on the same seeds, the speed-up over the first count, and
// how many seeds gave the first count's results (all of them, or the parallel
// planners are broken); for the adaptive planner also the serial fraction, the
// share of a one-worker session outside its batches of tasks.
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_stats.hpp"

namespace sextant::cli {

class ExactThreadsTable {
 public:
  explicit ExactThreadsTable(std::vector<int> counts) : counts_(std::move(counts)) {
    text_ << "| L | planner | threads | median wall ms | speed-up (ratio of medians) | median per-seed speed-up | "
             "same result | serial fraction (median) |\n|---|---|---|---|---|---|---|---|\n";
  }

  // A new depth with `planners` planners (the full one and each configuration).
  void start_depth(int depth, std::size_t planners) {
    depth_ = depth;
    wall_.assign(planners, std::vector<std::vector<double>>(counts_.size()));
    same_.assign(planners, std::vector<int>(counts_.size(), 0));
    serial_.assign(planners, {});
  }
  // One seed's serial fraction of planner p.
  void add_serial_fraction(std::size_t p, double s) { serial_[p].push_back(s); }
  // One seed of planner p at thread count k; `same`: its result is count 0's.
  void add(std::size_t p, std::size_t k, double wall_s, bool same) {
    wall_[p][k].push_back(wall_s);
    if (same) ++same_[p][k];
  }
  template <class NameOf>
  void finish_depth(NameOf name_of) {
    for (std::size_t p = 0; p < wall_.size(); ++p) {
      const std::vector<double>& base = wall_[p][0];
      for (std::size_t k = 0; k < counts_.size(); ++k) {
        const std::vector<double>& w = wall_[p][k];
        std::vector<double> ratios;
        for (std::size_t i = 0; i < w.size() && i < base.size(); ++i) ratios.push_back(base[i] / w[i]);
        const double speedup = median(base) / median(w);
        const std::string name = name_of(p);
        const bool has_serial = !serial_[p].empty();
        const std::string serial = has_serial ? std::to_string(median(serial_[p])) : std::string("-");
        char line[512];
        std::snprintf(line, sizeof line, "| %d | %s | %d | %.3f | %.2fx | %.2fx | %d/%zu | %s |\n", depth_,
                      name.c_str(), counts_[k], median(w) * 1e3, speedup, median(ratios), same_[p][k], w.size(),
                      serial.c_str());
        text_ << line;
        json_.push_back({{"depth", depth_},
                         {"planner", name},
                         {"threads", counts_[k]},
                         {"median_s", median(w)},
                         {"speedup_of_medians", speedup},
                         {"median_per_seed_speedup", median(ratios)},
                         {"same_result", same_[p][k]},
                         {"seeds", w.size()},
                         {"serial_fraction", has_serial ? nlohmann::json(median(serial_[p])) : nlohmann::json()}});
      }
    }
  }

  [[nodiscard]] std::string text() const { return text_.str(); }
  [[nodiscard]] const nlohmann::json& json() const { return json_; }

 private:
  std::vector<int> counts_;
  int depth_ = 0;
  std::vector<std::vector<std::vector<double>>> wall_;  // [planner][count][seed]
  std::vector<std::vector<int>> same_;                  // [planner][count]
  std::vector<std::vector<double>> serial_;             // [planner][seed]
  std::ostringstream text_;
  nlohmann::json json_ = nlohmann::json::array();
};

}  // namespace sextant::cli
