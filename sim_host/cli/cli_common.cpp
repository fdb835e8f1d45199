#include "cli_common.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>

namespace sextant::cli {

std::optional<int> parse_arguments(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": " << e.what() << "\n(run '" << app.get_name() << " --help' for the options)\n";
    return kExitUsage;
  }
  return std::nullopt;
}

std::string shortest_text(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

CLI::Validator finite_range(double lo, double hi) {
  const std::string range = shortest_text(lo) + ", " + shortest_text(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double value = 0.0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool number = error == std::errc() && end == text.data() + text.size();
        if (number && std::isfinite(value) && value >= lo && value <= hi) return {};
        return "expected a finite number in [" + range + "], got '" + text + "'";
      },
      "FLOAT in [" + range + "]");
}

namespace {

bool parse_seed(const std::string& text, std::uint64_t& seed) {
  if (text.empty() || text.size() > 20) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t seed = 0;
        if (parse_seed(text, seed)) return {};
        return "expected an integer in [0, 18446744073709551615], got '" + text + "'";
      },
      "UINT in [0, 2^64 - 1]");
}

int run_guarded(const char* command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << command << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << command << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << command << ": error: " << e.what() << "\n";
    return kExitFailure;
  }
}

Strategy parse_strategy(const std::string& name) { return name == "random" ? Strategy::random : Strategy::gap; }

LbRule parse_lb_rule(const std::string& name) {
  if (name == "paper") return LbRule::paper;
  if (name == "blind") return LbRule::blind;
  return LbRule::certified;
}

void print_json(const nlohmann::json& object) {
  std::cout << object.dump() << "\n";
  std::cout.flush();
}

}  // namespace sextant::cli
