#pragma once
// Shared plumbing of the subcommands: parsing with the contract's exit codes,
// input errors that name file, line and field, and JSON output.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "command.hpp"
#include "io/input_error.hpp"
#include "sextant/base/bound_rules.hpp"

namespace sextant::cli {

// Parses argv into `app`. Returns an exit code when the command should stop
// now (help printed: 0; a usage error: 2, with the message on stderr).
std::optional<int> parse_arguments(CLI::App& app, int argc, char** argv);

// The shortest text that reads back to the same double (std::to_chars).
std::string shortest_text(double x);

// Validators for what CLI11 lets through on its own: CLI::Range passes NaN
// (every comparison with NaN is false), and an unsigned option wraps "-1"
// into 2^64 - 1.
// A finite number in [lo, hi].
CLI::Validator finite_range(double lo, double hi);
// A seed: a decimal integer in [0, 2^64 - 1].
CLI::Validator seed_value();

// Runs `body` and turns errors into the contract's exit codes and a message
// on stderr: InputError -> 3, UsageError -> 2, anything else -> 1.
int run_guarded(const char* command, const std::function<int()>& body);

// The planners' --strategy and --lb-rule values (already checked by CLI11's
// IsMember: gap|random, certified|blind|paper) as the core enums.
Strategy parse_strategy(const std::string& name);
LbRule parse_lb_rule(const std::string& name);

// Prints exactly one JSON object on stdout.
void print_json(const nlohmann::json& object);

}  // namespace sextant::cli
