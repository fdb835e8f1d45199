// `sextant bench merge FILE...`: the --json outputs of the shards of one
// `sextant bench sparse ... --shard i/n` run (every i from 1 to n, once, with
// the same options) combined into the rows of the whole run: each row's
// sessions are put back in seed order and summarised by the same code as an
// unsharded run (bench_series.hpp for the adaptive rows,
// bench_focused_series.hpp for the focused planner's). The kernels' line is
// shard 1's. A file
// that is not such a shard is bad input (exit 3), named in the message.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_focused_series.hpp"
#include "bench_series.hpp"
#include "cli_common.hpp"
#include "io/deploy_beacons.hpp"

namespace sextant::cli {

void print_row(const nlohmann::json& r);
void print_mission_summary(const nlohmann::json& r);

namespace {

struct ShardFile {
  std::string path;
  nlohmann::json j;
};

[[noreturn]] void bad(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

BenchSession session_of(const nlohmann::json& r) {
  return {r.at("seed").get<int>(),
          r.at("step").get<int>(),
          r.at("full_s").get<double>(),
          r.at("adaptive_s").get<double>(),
          r.at("same_action").get<bool>(),
          r.at("certified").get<bool>(),
          r.at("outcome").get<std::string>(),
          r.at("regret_bound").get<double>()};
}

BenchMission mission_of(const nlohmann::json& r) {
  return {r.at("seed").get<int>(), r.at("reached_goal").get<bool>(), r.at("collisions").get<int>(),
          r.at("full_s").get<double>(), r.at("adaptive_s").get<double>()};
}

}  // namespace

int bench_merge(int argc, char** argv) {
  CLI::App app{"Combines the --json outputs of the shards of one `sextant bench sparse --shard i/n` run",
               "sextant bench merge"};
  std::vector<std::string> files;
  bool json = false;
  app.add_option("files", files, "the shards' JSON files (every i of i/n once)")->required();
  app.add_flag("--json", json, "print one JSON object on stdout");
  if (auto code = parse_arguments(app, argc, argv)) return *code;
  return run_guarded("sextant bench merge", [&]() -> int {
    std::vector<ShardFile> shards;
    shards.reserve(files.size());
    for (const std::string& path : files) shards.push_back({path, io::read_json_object(path)});
    int count = 0;
    std::vector<bool> seen;
    for (const ShardFile& f : shards) {
      if (f.j.value("bench", "") != "sparse") bad(f.path, "bench: expected the JSON of `sextant bench sparse --json`");
      if (!f.j.contains("shard") || !f.j["shard"].is_object()) {
        bad(f.path, "shard: missing; expected the output of a run with --shard i/n (n > 1)");
      }
      const nlohmann::json& s = f.j["shard"];
      if (!s.contains("index") || !s["index"].is_number_integer() || !s.contains("count") ||
          !s["count"].is_number_integer()) {
        bad(f.path, "shard: expected {\"index\": i, \"count\": n}");
      }
      const int i = s["index"].get<int>(), n = s["count"].get<int>();
      if (count == 0) {
        count = n;
        seen.assign(static_cast<std::size_t>(n) + 1, false);
      }
      if (n != count || i < 1 || i > n) {
        bad(f.path, "shard: " + std::to_string(i) + "/" + std::to_string(n) + " does not belong to a run of " +
                        std::to_string(count) + " shards");
      }
      if (seen[static_cast<std::size_t>(i)]) bad(f.path, "shard " + std::to_string(i) + " is given twice");
      seen[static_cast<std::size_t>(i)] = true;
      if (f.j.value("options", nlohmann::json()) != shards.front().j.value("options", nlohmann::json())) {
        bad(f.path, "options: differ from " + shards.front().path + "'s; shards of one run have the same options");
      }
      if (!f.j.contains("rows") || !f.j["rows"].is_array() ||
          f.j["rows"].size() != shards.front().j.value("rows", nlohmann::json::array()).size()) {
        bad(f.path, "rows: expected the same rows as " + shards.front().path);
      }
    }
    for (int i = 1; i <= count; ++i) {
      if (!seen[static_cast<std::size_t>(i)]) {
        throw InputError("shard " + std::to_string(i) + "/" + std::to_string(count) + " is missing");
      }
    }
    std::sort(shards.begin(), shards.end(), [](const ShardFile& a, const ShardFile& b) {
      return a.j["shard"]["index"].get<int>() < b.j["shard"]["index"].get<int>();
    });
    nlohmann::json rows = nlohmann::json::array();
    const std::size_t n_rows = shards.front().j["rows"].size();
    for (std::size_t r = 0; r < n_rows; ++r) {
      const nlohmann::json& first = shards.front().j["rows"][r];
      const std::string name = first.value("name", "");
      const bool focused_row = first.value("kind", "") == "focused";
      Series series;
      FocusedSeries focused;
      focused.threads = first.value("threads", 1);
      std::vector<BenchMission> missions;
      bool mission_row = false;
      for (const ShardFile& f : shards) {
        const nlohmann::json& row = f.j["rows"][r];
        if (row.value("name", "") != name)
          bad(f.path, "rows[" + std::to_string(r) + "]: expected the row '" + name + "'");
        try {
          for (const auto& s : row.at("session_records")) {
            if (focused_row) {
              focused.sessions.push_back(focused_session_of(s));
            } else {
              series.add(session_of(s));
            }
          }
          if (row.contains("mission_records")) {
            mission_row = true;
            for (const auto& m : row.at("mission_records")) {
              if (focused_row) {
                focused.add_mission(focused_mission_of(m));
              } else {
                missions.push_back(mission_of(m));
              }
            }
          }
        } catch (const nlohmann::json::exception& e) {
          bad(f.path, "rows[" + std::to_string(r) + "] ('" + name + "'): expected session records (" + e.what() + ")");
        }
      }
      const auto by_seed_and_step = [](const auto& a, const auto& b) {
        return a.seed != b.seed ? a.seed < b.seed : a.step < b.step;
      };
      const auto by_seed = [](const auto& a, const auto& b) { return a.seed < b.seed; };
      if (focused_row) {
        std::stable_sort(focused.sessions.begin(), focused.sessions.end(), by_seed_and_step);
        std::stable_sort(focused.missions.begin(), focused.missions.end(), by_seed);
        focused.mission_row = mission_row;
        rows.push_back(focused.json(name));
        print_focused_row(rows.back());
        continue;
      }
      std::stable_sort(series.sessions.begin(), series.sessions.end(), by_seed_and_step);
      std::stable_sort(missions.begin(), missions.end(), by_seed);
      rows.push_back(mission_row ? mission_row_json(series, missions, name) : series.json(name));
      print_row(rows.back());
      if (mission_row) print_mission_summary(rows.back());
    }
    if (json) {
      print_json({{"bench", "sparse"},
                  {"kernels", shards.front().j.value("kernels", nlohmann::json())},
                  {"rows", rows},
                  {"merged_shards", count}});
    }
    return kExitOk;
  });
}

}  // namespace sextant::cli
