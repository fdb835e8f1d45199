// libFuzzer target for the scenario JSON reader (sim_host/io/scenario.cpp).
// Any input must either be refused with cli::InputError (the reader's
// documented error, exit code 3 in the CLI) or give a scenario whose JSON
// form (scenario_to_json) reads back to the same JSON form. Any other
// exception escapes and is reported by libFuzzer; crashes, hangs, leaks and
// sanitizer reports are bugs too. Replayed over tests/fuzz/corpus/scenario by
// the host test host_fuzz_replay_scenario.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/input_error.hpp"
#include "sextant/beacon/host/scenario_file.hpp"

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sextant::beacon::host::ScenarioFile scenario;
  try {
    scenario = sextant::beacon::host::parse_scenario(text, "fuzz.json");
  } catch (const sextant::cli::InputError&) {
    return 0;
  }
  const nlohmann::json form = sextant::beacon::host::scenario_to_json(scenario.scenario);
  const sextant::beacon::host::ScenarioFile again =
      sextant::beacon::host::parse_scenario(form.dump(), "fuzz.json (written)");
  require(sextant::beacon::host::scenario_to_json(again.scenario) == form);
  return 0;
}
