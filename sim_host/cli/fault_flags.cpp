#include "fault_flags.hpp"

#include "cli_common.hpp"

namespace sextant::cli {

void add_fault_flags(CLI::App& app, beacon::host::FaultFlags& f) {
  app.add_option("--dropout", f.dropout, "probability that a reading is lost")->check(cli::finite_range(0.0, 1.0));
  app.add_option("--outliers", f.outlier, "probability that a reading is displaced (outlier)")
      ->check(cli::finite_range(0.0, 1.0));
  app.add_option("--nan", f.nan, "probability that a reading is NaN")->check(cli::finite_range(0.0, 1.0));
  app.add_option("--stuck", f.stuck, "probability that the sensor repeats its last report")
      ->check(cli::finite_range(0.0, 1.0));
  app.add_option("--delay", f.delay, "probability that an old reading arrives instead")
      ->check(cli::finite_range(0.0, 1.0));
  app.add_option("--delay-steps", f.delay_steps, "how many cycles a delayed reading is late")->check(CLI::Range(1, 15));
}

}  // namespace sextant::cli
