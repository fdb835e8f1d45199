#include "sextant/beacon/host/faults.hpp"

#include <cmath>
#include <limits>

#include "io/input_error.hpp"
#include "sextant/base/random.hpp"

namespace sextant::beacon::host {
namespace {

void check_probability(double p, const std::string& where, const char* key) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw cli::InputError(where + ": faults." + key + ": expected a probability in [0, 1], got " + std::to_string(p));
  }
}

double number_field(const nlohmann::json& j, const char* key, double fallback, const std::string& source) {
  if (!j.contains(key)) return fallback;
  if (!j.at(key).is_number()) throw cli::InputError(source + ": faults." + key + ": expected a number");
  return j.at(key).get<double>();
}

}  // namespace

void validate_faults(const FaultConfig& c, const std::string& where) {
  check_probability(c.dropout, where, "dropout");
  check_probability(c.outlier, where, "outlier");
  check_probability(c.nan, where, "nan");
  check_probability(c.stuck, where, "stuck");
  check_probability(c.delay, where, "delay");
  if (!(c.outlier_distance > 0.0 && c.outlier_distance <= 1000.0)) {
    throw cli::InputError(where + ": faults.outlier_distance: expected metres in (0, 1000]");
  }
  if (c.delay_steps < 1 || c.delay_steps > 15) {
    throw cli::InputError(where + ": faults.delay_steps: expected an integer in [1, 15]");
  }
}

FaultConfig faults_from_json(const nlohmann::json& j, const std::string& source) {
  FaultConfig c;
  if (j.is_null()) return c;
  if (!j.is_object()) throw cli::InputError(source + ": faults: expected an object");
  for (const auto& [key, value] : j.items()) {
    if (key != "dropout" && key != "outlier" && key != "outlier_distance" && key != "nan" && key != "stuck" &&
        key != "delay" && key != "delay_steps") {
      std::string message = source;
      message += ": faults.";
      message += key;
      message += ": unknown key (expected dropout, outlier, outlier_distance, nan, stuck, delay, delay_steps)";
      throw cli::InputError(message);
    }
  }
  c.dropout = number_field(j, "dropout", c.dropout, source);
  c.outlier = number_field(j, "outlier", c.outlier, source);
  c.outlier_distance = number_field(j, "outlier_distance", c.outlier_distance, source);
  c.nan = number_field(j, "nan", c.nan, source);
  c.stuck = number_field(j, "stuck", c.stuck, source);
  c.delay = number_field(j, "delay", c.delay, source);
  if (j.contains("delay_steps")) {
    if (!j.at("delay_steps").is_number_integer())
      throw cli::InputError(source + ": faults.delay_steps: expected an integer");
    c.delay_steps = j.at("delay_steps").get<int>();
  }
  validate_faults(c, source);
  return c;
}

FaultConfig apply_fault_flags(FaultConfig c, const FaultFlags& f) {
  if (f.dropout) c.dropout = *f.dropout;
  if (f.outlier) c.outlier = *f.outlier;
  if (f.nan) c.nan = *f.nan;
  if (f.stuck) c.stuck = *f.stuck;
  if (f.delay) c.delay = *f.delay;
  if (f.delay_steps) c.delay_steps = *f.delay_steps;
  validate_faults(c, "command line");
  return c;
}

nlohmann::json faults_to_json(const FaultConfig& c) {
  return {{"dropout", c.dropout},
          {"outlier", c.outlier},
          {"outlier_distance", c.outlier_distance},
          {"nan", c.nan},
          {"stuck", c.stuck},
          {"delay", c.delay},
          {"delay_steps", c.delay_steps}};
}

nlohmann::json to_json(const FaultCounts& n) {
  return {{"delivered", n.delivered}, {"dropouts", n.dropouts}, {"outliers", n.outliers},
          {"nans", n.nans},           {"stuck", n.stuck},       {"delayed", n.delayed}};
}

FaultInjector::FaultInjector(const FaultConfig& config, std::uint64_t seed) : config_(config), seed_(seed) {}

std::optional<SensorReading> FaultInjector::inject(std::uint32_t step, const SensorReading& clean) {
  history_[step % kHistory] = clean;
  history_step_[step % kHistory] = step;
  history_valid_[step % kHistory] = true;
  const RandomStream draws(seed_, child_key(0xFA17ull, step, 0), Purpose::world);
  // One draw per fault kind, fixed indices: changing one probability does
  // not reshuffle the others.
  if (draws.uniform(0) < config_.dropout) {
    ++counts_.dropouts;
    return std::nullopt;
  }
  SensorReading r = clean;
  const auto lag = static_cast<std::uint32_t>(config_.delay_steps);
  const std::uint32_t old_slot = (step - lag) % kHistory;
  const bool have_old = step >= lag && history_valid_[old_slot] && history_step_[old_slot] == step - lag;
  if (draws.uniform(1) < config_.delay && have_old) {
    r = history_[old_slot];  // keeps its old timestamp
    ++counts_.delayed;
  } else if (draws.uniform(2) < config_.stuck && last_delivered_) {
    r.value.measurement = last_delivered_->value.measurement;
    ++counts_.stuck;
  } else if (draws.uniform(3) < config_.nan) {
    r.value.measurement = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    ++counts_.nans;
  } else if (draws.uniform(4) < config_.outlier) {
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    const double angle = kTwoPi * draws.uniform(5);
    r.value.measurement[0] += config_.outlier_distance * std::cos(angle);
    r.value.measurement[1] += config_.outlier_distance * std::sin(angle);
    ++counts_.outliers;
  }
  last_delivered_ = r;
  ++counts_.delivered;
  return r;
}

}  // namespace sextant::beacon::host
