#include "sextant/beacon/host/scenario_file.hpp"

#include <cmath>
#include <sstream>

#include "io/input_error.hpp"
#include "io/text_file.hpp"
#include "sextant/firmware/mission_adapter.hpp"

namespace sextant::beacon::host {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& expected, const json& got) const {
    std::string shown = got.dump();
    if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
    throw cli::InputError(file_ + ": " + path + ": expected " + expected + ", got " + shown);
  }

  void only_keys(const json& object, const std::string& path, std::initializer_list<const char*> allowed) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      bool ok = false;
      for (const char* k : allowed) ok = ok || it.key() == k;
      if (!ok) {
        std::string list;
        for (const char* k : allowed) list += std::string(list.empty() ? "" : ", ") + k;
        std::string message = file_;
        message += ": ";
        if (!path.empty()) message += path + ".";
        message += it.key();
        message += ": unknown key (allowed: ";
        message += list;
        message += ")";
        throw cli::InputError(message);
      }
    }
  }

  const json& object(const json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, "an object", v);
    return v;
  }

  // A finite number in [lo, hi] (open at lo when lo_open).
  double number(const json& v, const std::string& path, double lo, double hi, bool lo_open = false) const {
    if (!v.is_number()) fail(path, describe(lo, hi, lo_open), v);
    const double x = v.get<double>();
    if (!std::isfinite(x) || (lo_open ? !(x > lo) : !(x >= lo)) || !(x <= hi)) fail(path, describe(lo, hi, lo_open), v);
    return x;
  }

  int integer(const json& v, const std::string& path, int lo, int hi) const {
    const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!v.is_number_integer()) fail(path, expected, v);
    const auto x = v.get<long long>();
    if (x < lo || x > hi) fail(path, expected, v);
    return static_cast<int>(x);
  }

  // A number within the field's row of the limits table.
  double number(const json& v, const std::string& path, beacon::MissionField f) const {
    const beacon::FieldLimit& l = beacon::limit(f);
    return number(v, path, l.lo, l.hi, l.lo_open);
  }

  // A point whose coordinates are within the field's row of the limits table.
  beacon::Point2 point(const json& v, const std::string& path, beacon::MissionField f) const {
    if (!v.is_array() || v.size() != 2) fail(path, "a point [x, y]", v);
    return {number(v[0], path + "[0]", f), number(v[1], path + "[1]", f)};
  }

  // An array whose number of entries is within the count field's row.
  const json& array(const json& v, const std::string& path, beacon::MissionField count) const {
    const beacon::FieldLimit& l = beacon::limit(count);
    return array(v, path, static_cast<std::size_t>(l.lo), static_cast<std::size_t>(l.hi));
  }

  const json& array(const json& v, const std::string& path, std::size_t min, std::size_t max) const {
    const std::string expected = "an array of " + std::to_string(min) + " to " + std::to_string(max) + " entries";
    if (!v.is_array() || v.size() < min || v.size() > max) fail(path, expected, v);
    return v;
  }

  static std::string describe(double lo, double hi, bool lo_open) {
    std::ostringstream s;
    s << "a number ";
    if (hi >= kMaxCoordinate * 1e6) {
      s << (lo_open ? "> " : ">= ") << lo;
    } else {
      s << "in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
    }
    return s.str();
  }

 private:
  std::string file_;
};

void read_into(const json& doc, Reader& rd, ScenarioFile& sc) {
  using F = beacon::MissionField;
  beacon::Scenario& m = sc.scenario;
  beacon::BeaconParams& p = m.model;
  rd.object(doc, "(top level)");
  rd.only_keys(doc, "",
               {"beacons", "obstacles", "goal", "motion_noise_var", "observation_noise", "initial_belief", "true_start",
                "actions", "steps", "goal_radius", "discount", "faults"});
  if (doc.contains("beacons")) {
    const json& b = rd.array(doc["beacons"], "beacons", F::beacons);
    p.beacons.clear();
    for (std::size_t i = 0; i < b.size(); ++i) {
      (void)p.beacons.push_back(rd.point(b[i], "beacons[" + std::to_string(i) + "]", F::beacon));
    }
  }
  if (doc.contains("obstacles")) {
    const json& o = rd.array(doc["obstacles"], "obstacles", F::obstacles);
    p.obstacles.clear();
    for (std::size_t i = 0; i < o.size(); ++i) {
      const std::string path = "obstacles[" + std::to_string(i) + "]";
      rd.object(o[i], path);
      rd.only_keys(o[i], path, {"center", "radius", "penalty"});
      beacon::Obstacle ob;
      if (!o[i].contains("center")) rd.fail(path + ".center", "a point [x, y] (required)", nullptr);
      ob.center = rd.point(o[i]["center"], path + ".center", F::obstacle_center);
      if (o[i].contains("radius")) ob.radius = rd.number(o[i]["radius"], path + ".radius", F::obstacle_radius);
      if (o[i].contains("penalty")) ob.penalty = rd.number(o[i]["penalty"], path + ".penalty", F::obstacle_penalty);
      (void)p.obstacles.push_back(ob);
    }
  }
  if (doc.contains("goal")) {
    const json& g = rd.object(doc["goal"], "goal");
    rd.only_keys(g, "goal", {"position", "reward_scale", "epsilon"});
    if (g.contains("position")) p.goal = rd.point(g["position"], "goal.position", F::goal_position);
    if (g.contains("reward_scale"))
      p.reward_scale = rd.number(g["reward_scale"], "goal.reward_scale", F::goal_reward_scale);
    if (g.contains("epsilon")) p.goal_epsilon = rd.number(g["epsilon"], "goal.epsilon", F::goal_epsilon);
  }
  if (doc.contains("motion_noise_var")) {
    p.motion_noise_var = rd.number(doc["motion_noise_var"], "motion_noise_var", F::motion_noise_var);
  }
  if (doc.contains("observation_noise")) {
    const json& o = rd.object(doc["observation_noise"], "observation_noise");
    rd.only_keys(o, "observation_noise", {"law", "base_var"});
    if (o.contains("law")) {
      const json& law = o["law"];
      const std::string expected = "one of \"grows-with-distance\", \"paper-literal\", \"constant\"";
      if (!law.is_string()) rd.fail("observation_noise.law", expected, law);
      const std::string s = law.get<std::string>();
      if (s == "grows-with-distance") {
        p.noise_law = beacon::NoiseLaw::grows_with_distance;
      } else if (s == "paper-literal") {
        p.noise_law = beacon::NoiseLaw::paper_literal;
      } else if (s == "constant") {
        p.noise_law = beacon::NoiseLaw::constant;
      } else {
        rd.fail("observation_noise.law", expected, law);
      }
    }
    if (o.contains("base_var"))
      p.noise_base_var = rd.number(o["base_var"], "observation_noise.base_var", F::noise_base_var);
  }
  if (doc.contains("initial_belief")) {
    const json& b = rd.object(doc["initial_belief"], "initial_belief");
    rd.only_keys(b, "initial_belief", {"mean", "cov"});
    if (b.contains("mean")) m.initial_mean = rd.point(b["mean"], "initial_belief.mean", F::initial_mean);
    if (b.contains("cov")) {
      const json& c = b["cov"];
      const std::string expected = "a symmetric positive definite 2x2 matrix [[a, b], [b, c]]";
      if (!c.is_array() || c.size() != 2 || !c[0].is_array() || c[0].size() != 2 || !c[1].is_array() ||
          c[1].size() != 2) {
        rd.fail("initial_belief.cov", expected, c);
      }
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          m.initial_cov[i][j] =
              rd.number(c[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)],
                        "initial_belief.cov[" + std::to_string(i) + "][" + std::to_string(j) + "]", F::initial_cov);
        }
      }
      double l[2][2];
      if (!beacon::cholesky2(m.initial_cov, l)) rd.fail("initial_belief.cov", expected, c);
    }
  }
  if (doc.contains("true_start")) m.true_start = rd.point(doc["true_start"], "true_start", F::true_start);
  if (doc.contains("actions")) {
    const json& a = rd.array(doc["actions"], "actions", F::actions);
    p.actions.clear();
    for (std::size_t i = 0; i < a.size(); ++i) {
      (void)p.actions.push_back(rd.point(a[i], "actions[" + std::to_string(i) + "]", F::action));
    }
  }
  if (doc.contains("steps"))
    m.steps = rd.integer(doc["steps"], "steps", static_cast<int>(beacon::limit(F::steps).lo),
                         static_cast<int>(beacon::limit(F::steps).hi));
  if (doc.contains("goal_radius")) m.goal_radius = rd.number(doc["goal_radius"], "goal_radius", F::goal_radius);
  if (doc.contains("discount")) p.discount = rd.number(doc["discount"], "discount", F::discount);
  if (doc.contains("faults")) sc.faults = rd.object(doc["faults"], "faults");
}

// Refuses nesting deeper than kMaxScenarioNesting before the JSON parser
// sees it (the parser itself would take any depth, and printing such a value
// in a message recurses once per level), naming the line where it gets too
// deep. Brackets inside strings do not count.
void check_nesting(const std::string& text, const std::string& name) {
  int depth = 0;
  int line = 1;
  bool in_string = false;
  bool escaped = false;
  for (const char c : text) {
    if (c == '\n') ++line;
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxScenarioNesting) {
        throw cli::InputError(name + ":" + std::to_string(line) +
                              ": (parse): expected arrays and objects nested at most " +
                              std::to_string(kMaxScenarioNesting) + " deep, got deeper");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

ScenarioFile parse_scenario(const std::string& text, const std::string& name) {
  if (text.size() > kMaxScenarioBytes) {
    throw cli::InputError(io::too_large_message(name, kMaxScenarioBytes, std::to_string(text.size())));
  }
  check_nesting(text, name);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw cli::InputError(name + ": (parse): expected valid JSON, got an error at byte " + std::to_string(e.byte) +
                          ": " + e.what());
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw cli::InputError(name + ": (parse): expected valid JSON, got " + e.what());
  }
  Reader rd(name);
  ScenarioFile sc;
  sc.source = name;
  read_into(doc, rd, sc);
  if (validate(sc.scenario) != Status::ok) {
    throw cli::InputError(name + ": (scenario): expected a valid scenario, got one the model rejects");
  }
  return sc;
}

ScenarioFile read_scenario(const std::string& path) {
  return parse_scenario(io::read_text_file(path, kMaxScenarioBytes), path);
}

nlohmann::json scenario_to_json(const beacon::Scenario& m) {
  const beacon::BeaconParams& p = m.model;
  json j;
  j["beacons"] = json::array();
  for (const auto& b : p.beacons) j["beacons"].push_back({b.x, b.y});
  j["obstacles"] = json::array();
  for (const auto& o : p.obstacles) {
    j["obstacles"].push_back({{"center", {o.center.x, o.center.y}}, {"radius", o.radius}, {"penalty", o.penalty}});
  }
  j["goal"] = {{"position", {p.goal.x, p.goal.y}}, {"reward_scale", p.reward_scale}, {"epsilon", p.goal_epsilon}};
  j["motion_noise_var"] = p.motion_noise_var;
  j["observation_noise"] = {{"law", beacon::to_string(p.noise_law)}, {"base_var", p.noise_base_var}};
  j["initial_belief"] = {{"mean", {m.initial_mean.x, m.initial_mean.y}},
                         {"cov",
                          {{m.initial_cov[0][0], m.initial_cov[0][1]}, {m.initial_cov[1][0], m.initial_cov[1][1]}}}};
  j["true_start"] = {m.true_start.x, m.true_start.y};
  j["actions"] = json::array();
  for (const auto& a : p.actions) j["actions"].push_back({a.x, a.y});
  j["steps"] = m.steps;
  j["goal_radius"] = m.goal_radius;
  j["discount"] = p.discount;
  return j;
}

std::string mission_field_path(beacon::MissionField field, std::uint16_t index) {
  std::string path = beacon::limit(field).name;
  const std::size_t at = path.find("[]");
  if (at == std::string::npos) return path;
  // Assembled piece by piece: GCC 12's -Wrestrict misreads `"[" + to_string(i)`
  // at -O2 (a false positive that -Werror turns into a failed release build).
  std::string element = path.substr(0, at);
  element += '[';
  element += index == sextant::firmware::kNoFieldIndex ? std::string("?") : std::to_string(index);
  element += ']';
  element += path.substr(at + 2);
  return element;
}

std::string mission_field_range(beacon::MissionField field) {
  using F = beacon::MissionField;
  const beacon::FieldLimit& l = beacon::limit(field);
  const std::string lo = std::to_string(static_cast<long long>(l.lo));
  const std::string hi = std::to_string(static_cast<long long>(l.hi));
  if (field == F::beacons || field == F::obstacles || field == F::actions) {
    return "an array of " + lo + " to " + hi + " entries";
  }
  if (field == F::format) return "mission format " + lo;
  if (field == F::size) return "exactly the bytes of one mission";
  if (field == F::none) return "a valid scenario";
  if (field == F::noise_law) return "one of \"grows-with-distance\", \"paper-literal\", \"constant\"";
  if (l.integer) return "an integer in [" + lo + ", " + hi + "]";
  const std::string range = Reader::describe(l.lo, l.hi, l.lo_open);
  return field == F::initial_cov ? "a symmetric positive definite 2x2 matrix, entries " + range : range;
}

}  // namespace sextant::beacon::host
