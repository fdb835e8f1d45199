#include "cli_common.hpp"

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

int run_guarded(const char* command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << command << ": " << e.what() << "\n";
    return kExitBadInput;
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
