#pragma once
// The sessions of one focused row of `sextant bench sparse` and the row's
// summary. As for the adaptive rows (bench_series.hpp), every session is kept
// as it was measured, and the summary is a function of the sessions alone, so
// that the rows of shards run apart (--shard i/n) merge into the rows of the
// whole run (`sextant bench merge`).
#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "sextant/base/panic.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sparse_cli.hpp"

namespace sextant::cli {

// One focused session; `checked` when the full planner planned the same
// belief with the same seed (full_s, agree); `timed_on_threads` when it was
// also planned on worker threads (wall clock, bench_focused.cpp).
struct FocusedSession {
  int seed = 0;
  int step = 0;  // within a mission (0 for a first session)
  double focused_s = 0.0;
  int action = -1;
  bool certified = false;
  std::string outcome;
  double expanded = 0.0, opened = 0.0, regret_bound = 0.0;
  bool checked = false;
  double full_s = 0.0;
  bool agree = false;
  bool timed_on_threads = false;
  double serial_wall_s = 0.0, threads_wall_s = 0.0, serial_fraction = 0.0;
  bool identical_to_serial = false;
};

// One mission the focused planner drove.
struct FocusedMission {
  int seed = 0;
  bool reached = false;
  int collisions = 0;
  double focused_s = 0.0;  // planning time of the whole mission
};

struct FocusedSeries {
  std::vector<FocusedSession> sessions;
  std::vector<FocusedMission> missions;
  bool mission_row = false;  // a row of mission steps: the missions' summary too
  int threads = 1;

  void add(const SparseResult& r, const sparse::FocusedStats& st, double seconds, int seed, int step) {
    FocusedSession s;
    s.seed = seed;
    s.step = step;
    s.focused_s = seconds;
    s.action = r.action;
    s.certified = r.certified;
    s.outcome = sparse::to_string(r.outcome);
    s.expanded = static_cast<double>(st.expanded_nodes);
    s.opened = static_cast<double>(st.opened_posteriors);
    s.regret_bound = r.regret_bound;
    sessions.push_back(s);
  }
  // The full planner's session f on the same belief and seed as the focused
  // session r, the last one added.
  void check(const SparseResult& r, const SparseResult& f, double full_seconds) {
    SEXTANT_CHECK(!sessions.empty());
    FocusedSession& s = sessions.back();
    s.checked = true;
    s.full_s = full_seconds;
    s.agree = r.action == f.action;
    // The bounds are on the full planner's own Q, so this is a bug, not noise.
    if (r.certified && !s.agree) {
      std::fprintf(stderr,
                   "\n*** WARNING: the focused planner CERTIFIED action %d, but the full planner chose %d "
                   "(seed %d, step %d): its certificate is broken ***\n\n",
                   r.action, f.action, s.seed, s.step);
    }
  }
  // The last session added, planned again serially and on worker threads.
  void add_threads(double serial_wall_s, double threads_wall_s, bool identical, double serial_fraction) {
    SEXTANT_CHECK(!sessions.empty());
    FocusedSession& s = sessions.back();
    s.timed_on_threads = true;
    s.serial_wall_s = serial_wall_s;
    s.threads_wall_s = threads_wall_s;
    s.identical_to_serial = identical;
    s.serial_fraction = serial_fraction;
  }
  void add_mission(const FocusedMission& m) { missions.push_back(m); }

  nlohmann::json json(const std::string& name) const;
};

inline nlohmann::json FocusedSeries::json(const std::string& name) const {
  std::vector<double> focused, full, expanded, opened, regret, serial, threaded, fraction;
  int certified = 0, checked = 0, certified_checked = 0, agree = 0, certified_agree = 0, identical = 0;
  std::map<std::string, int> outcomes;
  nlohmann::json raw = nlohmann::json::array();
  for (const FocusedSession& s : sessions) {
    focused.push_back(s.focused_s);
    expanded.push_back(s.expanded);
    opened.push_back(s.opened);
    regret.push_back(s.regret_bound);
    certified += s.certified ? 1 : 0;
    ++outcomes[s.outcome];
    nlohmann::json record{{"seed", s.seed},
                          {"step", s.step},
                          {"focused_s", s.focused_s},
                          {"action", s.action},
                          {"certified", s.certified},
                          {"outcome", s.outcome},
                          {"nodes_expanded", s.expanded},
                          {"opened_posteriors", s.opened},
                          {"regret_bound", s.regret_bound}};
    if (s.checked) {
      full.push_back(s.full_s);
      ++checked;
      agree += s.agree ? 1 : 0;
      certified_checked += s.certified ? 1 : 0;
      certified_agree += s.certified && s.agree ? 1 : 0;
      record["full_s"] = s.full_s;
      record["same_action"] = s.agree;
    }
    if (s.timed_on_threads) {
      serial.push_back(s.serial_wall_s);
      threaded.push_back(s.threads_wall_s);
      fraction.push_back(s.serial_fraction);
      identical += s.identical_to_serial ? 1 : 0;
      record["serial_wall_s"] = s.serial_wall_s;
      record["threads_wall_s"] = s.threads_wall_s;
      record["identical_to_serial"] = s.identical_to_serial;
      record["serial_fraction"] = s.serial_fraction;
    }
    raw.push_back(record);
  }
  const double mf = median(full), mo = median(focused);
  const int n = static_cast<int>(sessions.size());
  nlohmann::json row{{"name", name},
                     {"kind", "focused"},
                     {"threads", threads},
                     {"sessions", n},
                     {"median_focused_s", mo},
                     {"p90_focused_s", p90_of(focused)},
                     {"median_full_s", mf},
                     {"ratio_full_over_focused", mo > 0 && !full.empty() ? mf / mo : 0.0},
                     {"certified", certified},
                     {"certified_fraction", n > 0 ? static_cast<double>(certified) / n : 0.0},
                     {"checked_against_full", checked},
                     {"same_action", agree},
                     {"certified_checked", certified_checked},
                     {"certified_same_action", certified_agree},
                     {"certified_broken", certified_checked - certified_agree},
                     {"median_nodes_expanded", median(expanded)},
                     {"median_opened_posteriors", median(opened)},
                     {"median_regret_bound", median(regret)},
                     {"outcomes", outcomes},
                     {"session_records", raw}};
  if (!serial.empty()) {
    const double ms = median(serial), mt = median(threaded);
    row["median_focused_serial_wall_s"] = ms;
    row["median_focused_threads_wall_s"] = mt;
    row["speedup_threads"] = mt > 0 ? ms / mt : 0.0;
    row["identical_to_serial"] = identical;
    row["median_serial_fraction"] = median(fraction);
  }
  if (mission_row) {
    int reached = 0, collisions = 0;
    std::vector<double> times;
    nlohmann::json records = nlohmann::json::array();
    for (const FocusedMission& m : missions) {
      reached += m.reached ? 1 : 0;
      collisions += m.collisions;
      times.push_back(m.focused_s);
      records.push_back(
          {{"seed", m.seed}, {"reached_goal", m.reached}, {"collisions", m.collisions}, {"focused_s", m.focused_s}});
    }
    row["missions"] = static_cast<int>(missions.size());
    row["reached_goal"] = reached;
    row["collisions"] = collisions;
    row["median_mission_focused_s"] = median(times);
    row["mission_records"] = records;
  }
  return row;
}

// A focused row's records read back (`sextant bench merge`); nlohmann's
// exceptions name what is missing.
inline FocusedSession focused_session_of(const nlohmann::json& r) {
  FocusedSession s;
  s.seed = r.at("seed").get<int>();
  s.step = r.at("step").get<int>();
  s.focused_s = r.at("focused_s").get<double>();
  s.action = r.at("action").get<int>();
  s.certified = r.at("certified").get<bool>();
  s.outcome = r.at("outcome").get<std::string>();
  s.expanded = r.at("nodes_expanded").get<double>();
  s.opened = r.at("opened_posteriors").get<double>();
  s.regret_bound = r.at("regret_bound").get<double>();
  s.checked = r.contains("full_s");
  if (s.checked) {
    s.full_s = r.at("full_s").get<double>();
    s.agree = r.at("same_action").get<bool>();
  }
  s.timed_on_threads = r.contains("threads_wall_s");
  if (s.timed_on_threads) {
    s.serial_wall_s = r.at("serial_wall_s").get<double>();
    s.threads_wall_s = r.at("threads_wall_s").get<double>();
    s.identical_to_serial = r.at("identical_to_serial").get<bool>();
    s.serial_fraction = r.at("serial_fraction").get<double>();
  }
  return s;
}

inline FocusedMission focused_mission_of(const nlohmann::json& r) {
  return {r.at("seed").get<int>(), r.at("reached_goal").get<bool>(), r.at("collisions").get<int>(),
          r.at("focused_s").get<double>()};
}

// A focused row on stderr (a loud line when a certificate was broken), with
// the threads' and the missions' lines where the row has them.
void print_focused_row(const nlohmann::json& r);

}  // namespace sextant::cli
