#pragma once
// `--shard i/n` of the benchmarks: shard i of n runs the seeds s with
// (s - 1) mod n = i - 1, so n shards run every seed exactly once, on as many
// processes or machines; `sextant bench merge` puts their JSON back together.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace sextant::cli {

struct Shard {
  int index = 1;  // 1-based
  int count = 1;
  [[nodiscard]] bool has(int seed) const { return (seed - 1) % count == index - 1; }
  [[nodiscard]] nlohmann::json json() const { return {{"index", index}, {"count", count}}; }
};

// "i/n" with 1 <= i <= n <= 10000; "" when valid, else what was expected.
inline std::string parse_shard(const std::string& text, Shard& out) {
  std::string expected = "expected i/n with integers 1 <= i <= n <= 10000, got '" + text + "'";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) return expected;
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  for (const std::string* part : {&a, &b}) {
    if (part->size() > 5) return expected;
    for (const char c : *part) {
      if (c < '0' || c > '9') return expected;
    }
  }
  const int i = std::stoi(a), n = std::stoi(b);
  if (i < 1 || n < 1 || i > n || n > 10000) return expected;
  out = {i, n};
  return {};
}

inline void add_shard_option(CLI::App& app, Shard& shard) {
  app.add_option_function<std::string>(
         "--shard",
         [&shard](const std::string& text) {
           const std::string error = parse_shard(text, shard);
           if (!error.empty()) throw CLI::ValidationError("--shard", error);
         },
         "run shard i of n of the seeds (seeds s with (s - 1) mod n = i - 1); `sextant bench merge` combines the "
         "shards' --json outputs")
      ->type_name("i/n");
}

}  // namespace sextant::cli
