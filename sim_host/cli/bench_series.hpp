#pragma once
// The sessions of one row of `sextant bench sparse` and the row's summary.
// Each session is kept as it was measured (its seed, step, times, agreement,
// outcome), so that the rows of shards run apart (--shard i/n) can be merged
// into the rows of the whole run (`sextant bench merge`): the summary is a
// function of the sessions alone, whatever process measured them.
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_stats.hpp"

namespace sextant::cli {

struct BenchSession {
  int seed = 0;
  int step = 0;  // within a mission (0 for a first session)
  double full_s = 0.0, adaptive_s = 0.0;
  bool agree = false, certified = false;
  std::string outcome;  // how the adaptive session ended
  double regret_bound = 0.0;
};

struct Series {
  std::vector<BenchSession> sessions;

  void add(const BenchSession& s) { sessions.push_back(s); }

  nlohmann::json json(const std::string& name) const {
    std::vector<double> full, adaptive, regret_bounds;
    std::map<std::string, int> outcomes;
    int agree = 0, certified = 0;
    for (const BenchSession& s : sessions) {
      full.push_back(s.full_s);
      adaptive.push_back(s.adaptive_s);
      regret_bounds.push_back(s.regret_bound);
      ++outcomes[s.outcome];
      agree += s.agree ? 1 : 0;
      certified += s.certified ? 1 : 0;
    }
    const int n = static_cast<int>(sessions.size());
    const double mf = median(full), ma = median(adaptive);
    int under_50ms = 0;
    for (double t : adaptive) under_50ms += t < 0.05 ? 1 : 0;
    nlohmann::json raw = nlohmann::json::array();
    for (const BenchSession& s : sessions) {
      raw.push_back({{"seed", s.seed},
                     {"step", s.step},
                     {"full_s", s.full_s},
                     {"adaptive_s", s.adaptive_s},
                     {"same_action", s.agree},
                     {"certified", s.certified},
                     {"outcome", s.outcome},
                     {"regret_bound", s.regret_bound}});
    }
    return {{"name", name},
            {"sessions", n},
            {"median_full_s", mf},
            {"median_adaptive_s", ma},
            {"p90_adaptive_s", p90_of(adaptive)},
            {"adaptive_under_50ms", under_50ms},
            {"ratio", ma > 0 ? mf / ma : 0.0},
            {"same_action", agree},
            {"same_action_fraction", n > 0 ? static_cast<double>(agree) / n : 0.0},
            {"certified", certified},
            {"outcomes", outcomes},
            {"median_regret_bound", median(regret_bounds)},
            {"session_records", raw}};
  }
};

// One mission of the mission row: its seed, whether it ended at the goal,
// its collisions and its planning time per planner.
struct BenchMission {
  int seed = 0;
  bool reached = false;
  int collisions = 0;
  double full_s = 0.0, adaptive_s = 0.0;
};

// The mission row: the steps' summary plus the missions'.
inline nlohmann::json mission_row_json(const Series& steps, const std::vector<BenchMission>& missions,
                                       const std::string& name) {
  nlohmann::json r = steps.json(name);
  int reached = 0, collisions = 0;
  std::vector<double> full, adaptive;
  nlohmann::json raw = nlohmann::json::array();
  for (const BenchMission& m : missions) {
    reached += m.reached ? 1 : 0;
    collisions += m.collisions;
    full.push_back(m.full_s);
    adaptive.push_back(m.adaptive_s);
    raw.push_back({{"seed", m.seed},
                   {"reached_goal", m.reached},
                   {"collisions", m.collisions},
                   {"full_s", m.full_s},
                   {"adaptive_s", m.adaptive_s}});
  }
  r["missions"] = static_cast<int>(missions.size());
  r["reached_goal"] = reached;
  r["collisions"] = collisions;
  r["median_mission_full_s"] = median(full);
  r["median_mission_adaptive_s"] = median(adaptive);
  r["mission_records"] = raw;
  return r;
}

}  // namespace sextant::cli
