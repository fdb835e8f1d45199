// `sextant deploy`: greedy sensor (beacon) deployment on an N x N grid in the
// conservative information space (docs/cli.md; docs/algorithm.md section 9).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "io/cpu_clock.hpp"
#include "io/deploy_beacons.hpp"
#include "io/deploy_prior.hpp"
#include "io/deploy_session.hpp"
#include "report/deploy_heatmap.hpp"
#include "sextant/base/random.hpp"

namespace sextant::cli {
namespace {

// n = N^2 cells; R and the set-up scratch are n x n doubles each, so N = 50
// (n = 2500) needs 100 MB, and the naive method's O(n^3) per decision is
// already minutes there.
constexpr int kMaxGrid = 50;

int deploy_usage_error(const std::string& message) {
  std::cerr << "deploy: " << message << "\n(run 'deploy --help' for the options)\n";
  return kExitUsage;
}

std::string format(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

infospace::Method parse_method(const std::string& name) {
  if (name == "naive") return infospace::Method::naive;
  if (name == "conservative") return infospace::Method::conservative;
  return infospace::Method::exact;
}

// Positive weights summing to 1, drawn from the seed: a non-uniform
// conservative space, under which its decisions may differ from the exact ones.
Eigen::VectorXd random_weights(infospace::Index n, std::uint64_t seed) {
  const RandomStream stream(seed, 0x3E1647u, Purpose::problem);
  Eigen::VectorXd w(n);
  for (infospace::Index i = 0; i < n; ++i) w(i) = 0.05 + stream.uniform(static_cast<std::uint32_t>(i));
  return w / w.sum();
}

std::vector<infospace::Index> cells_of(const io::DeployRun& run) {
  std::vector<infospace::Index> cells;
  for (const infospace::Decision& d : run.decisions) cells.push_back(d.cell);
  return cells;
}

}  // namespace

int cmd_deploy(int argc, char** argv) {
  CLI::App app{
      "Greedy sensor deployment on an N x N grid (cell c = row * N + col): k unary measurements\n"
      "z = x_c + v, v ~ N(0, noise-var), each placed where it most increases log|Lambda| of the\n"
      "Gaussian belief. --method naive scores each candidate by Givens rotations of R (O(n^2) each);\n"
      "conservative scores it in Lambda_c = diag(w_i / Sigma_ii), exact by the determinant lemma\n"
      "(both O(1) each once diag(Sigma) is recovered from R). See docs/deploy.md.",
      "deploy"};
  int grid = 0;
  int sensors = 0;
  std::string method_name;
  std::string prior_kind = "random";
  std::string prior_cov;
  double noise_var = 0.1;
  std::uint64_t seed = 1;
  double length_scale = 3.0;
  double nugget = 0.01;
  std::string weights_kind = "uniform";
  std::string svg_path, beacons_out, scenario_base;
  double cell_size = 1.0;
  std::string origin = "0,0";
  bool json = false;

  app.add_option("--grid", grid, "grid side N, in [1, " + std::to_string(kMaxGrid) + "]; n = N*N cells")
      ->required()
      ->check(CLI::Range(1, kMaxGrid));
  app.add_option("--sensors", sensors, "number of sensors k, in [1, n]")
      ->required()
      ->check(CLI::Range(1, kMaxGrid * kMaxGrid));
  app.add_option("--method", method_name, "naive | conservative | exact")
      ->required()
      ->check(CLI::IsMember({"naive", "conservative", "exact"}));
  auto* prior_option = app.add_option("--prior", prior_kind, "generated prior: random | smooth (default random)")
                           ->check(CLI::IsMember({"random", "smooth"}));
  app.add_option("--prior-cov", prior_cov, "CSV file of the n x n prior covariance (row-major cells)")
      ->excludes(prior_option);
  app.add_option("--noise-var", noise_var, "measurement noise variance, > 0 (default 0.1)");
  app.add_option("--seed", seed, "seed of the generated prior, in [0, 2^64 - 1] (default 1)")->check(seed_value());
  app.add_option("--length-scale", length_scale, "smooth prior: kernel length scale in cells, > 0 (default 3)");
  app.add_option("--nugget", nugget, "smooth prior: variance added on the diagonal, > 0 (default 0.01)");
  app.add_option("--weights", weights_kind,
                 "conservative weights: uniform (w_i = 1/n, the paper's) | random (seeded, positive, sum 1)")
      ->check(CLI::IsMember({"uniform", "random"}));
  app.add_option("--svg", svg_path, "write an SVG heat map of prior and posterior variance to FILE");
  app.add_option("--beacons-out", beacons_out, "write a navigation scenario whose \"beacons\" are the chosen cells");
  app.add_option("--scenario", scenario_base, "with --beacons-out: copy this scenario's other keys");
  app.add_option("--cell-size", cell_size, "with --beacons-out: cell side in world units, > 0 (default 1)");
  app.add_option("--origin", origin, "with --beacons-out: world position X,Y of the grid's corner (default 0,0)");
  app.add_flag("--json", json, "print one JSON object");
  if (const auto code = parse_arguments(app, argc, argv)) return *code;

  const infospace::Index n = static_cast<infospace::Index>(grid) * grid;
  if (sensors > n) {
    return deploy_usage_error("--sensors: expected a number in [1, n = " + std::to_string(n) + "], got " +
                              std::to_string(sensors));
  }
  if (!(noise_var > 0.0) || !std::isfinite(noise_var)) {
    return deploy_usage_error("--noise-var: expected a finite number > 0, got " + format(noise_var));
  }
  if (!(length_scale > 0.0) || !std::isfinite(length_scale)) {
    return deploy_usage_error("--length-scale: expected a finite number > 0, got " + format(length_scale));
  }
  if (!(nugget > 0.0) || !std::isfinite(nugget)) {
    return deploy_usage_error("--nugget: expected a finite number > 0, got " + format(nugget));
  }
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    return deploy_usage_error("--cell-size: expected a finite number > 0, got " + format(cell_size));
  }
  io::GridPlacement placement;
  placement.grid = grid;
  placement.cell_size = cell_size;
  {
    const std::size_t comma = origin.find(',');
    char* end_x = nullptr;
    char* end_y = nullptr;
    bool ok = comma != std::string::npos;
    if (ok) {
      const std::string xs = origin.substr(0, comma), ys = origin.substr(comma + 1);
      placement.origin_x = std::strtod(xs.c_str(), &end_x);
      placement.origin_y = std::strtod(ys.c_str(), &end_y);
      ok = !xs.empty() && !ys.empty() && *end_x == '\0' && *end_y == '\0' && std::isfinite(placement.origin_x) &&
           std::isfinite(placement.origin_y);
    }
    if (!ok) return deploy_usage_error("--origin: expected two finite numbers X,Y, got '" + origin + "'");
  }
  if (!scenario_base.empty() && beacons_out.empty()) {
    return deploy_usage_error("--scenario: only meaningful with --beacons-out FILE");
  }
  const infospace::Method method = parse_method(method_name);

  return run_guarded("deploy", [&]() -> int {
    // Read every input file before any work, so that a bad file costs nothing.
    const nlohmann::json base = scenario_base.empty() ? nlohmann::json::object() : io::read_json_object(scenario_base);
    const auto prior_start = std::chrono::steady_clock::now();
    const io::DeployPrior prior = !prior_cov.empty()       ? io::read_prior_csv(prior_cov, grid)
                                  : prior_kind == "smooth" ? io::make_smooth_prior(grid, length_scale, nugget, seed)
                                                           : io::make_random_prior(grid, seed);
    const double prior_s = io::seconds_since(prior_start);

    io::DeploySession session(n);
    const double factorise_s = session.factorise(prior);
    infospace::Recursion recursion = infospace::Recursion::dense;
    const double marginals_s = session.recover_marginals(&recursion);
    if (weights_kind == "random") session.set_weights(random_weights(n, seed));
    // Posterior variances are always reported (for naive they cost one more
    // recursion on the final R, outside the timed loop).
    const io::DeployRun run = session.run(method, noise_var, sensors, true);
    // With non-uniform weights the conservative choice may depart from the
    // exact one: run exact too (O(n^2) per decision) and say whether they agree.
    std::vector<infospace::Index> exact_cells;
    if (method == infospace::Method::conservative && weights_kind != "uniform") {
      exact_cells = cells_of(session.run(infospace::Method::exact, noise_var, sensors, false));
    }
    const std::vector<infospace::Index> chosen = cells_of(run);

    if (!svg_path.empty()) {
      report::DeployHeatmapInput heat;
      heat.grid = grid;
      heat.prior_variance = session.prior_variance();
      heat.posterior_variance = run.posterior_variance;
      heat.chosen = chosen;
      heat.title = "sextant deploy: " + std::to_string(grid) + " x " + std::to_string(grid) + ", " +
                   std::to_string(sensors) + " sensors, method " + method_name + ", noise variance " +
                   format(noise_var) + ", prior " + prior.description;
      io::write_file_atomically(svg_path, report::deploy_heatmap_svg(heat));
    }
    if (!beacons_out.empty()) {
      const nlohmann::json scenario = io::scenario_with_beacons(base, io::beacon_positions(chosen, placement));
      io::write_file_atomically(beacons_out, scenario.dump(2) + "\n");
    }

    const double setup_s = prior_s + factorise_s + marginals_s;
    if (json) {
      nlohmann::json out;
      out["method"] = method_name;
      out["chosen"] = chosen;
      out["time_s"] = run.time_s;
      out["setup_time_s"] = setup_s;
      out["setup"] = {{"prior_s", prior_s},
                      {"factorise_s", factorise_s},
                      {"marginals_s", marginals_s},
                      {"recursion", recursion == infospace::Recursion::dense ? "dense" : "sparse"}};
      out["grid"] = grid;
      out["n"] = n;
      out["sensors"] = sensors;
      out["noise_var"] = noise_var;
      out["prior"] = prior.description;
      out["weights"] = weights_kind;
      nlohmann::json rc = nlohmann::json::array(), gains = nlohmann::json::array();
      for (const infospace::Decision& d : run.decisions) {
        const auto [row, col] = io::cell_row_col(d.cell, grid);
        rc.push_back({row, col});
        gains.push_back(d.gain);
      }
      out["chosen_row_col"] = rc;
      out["gains"] = gains;
      out["log_det_prior"] = run.log_det_prior;
      out["log_det_posterior"] = run.log_det_posterior;
      out["mean_variance_prior"] = session.prior_variance().mean();
      out["mean_variance_posterior"] = run.posterior_variance.mean();
      if (!exact_cells.empty()) {
        out["exact_chosen"] = exact_cells;
        out["agrees_with_exact"] = exact_cells == chosen;
      }
      print_json(out);
      return kExitOk;
    }
    std::cout << "sextant deploy: " << grid << " x " << grid << " grid (n = " << n << "), " << sensors
              << " sensors, method " << method_name << ", noise variance " << format(noise_var) << "\n";
    std::cout << "prior: " << prior.description << "\n";
    std::cout << "set-up: prior " << format(prior_s) << " s, factorisation " << format(factorise_s)
              << " s, diag(Sigma) by the " << (recursion == infospace::Recursion::dense ? "dense" : "sparse")
              << " recursion " << format(marginals_s) << " s\n";
    std::cout << "  #   cell  (row, col)   prior var    gain\n";
    for (std::size_t t = 0; t < run.decisions.size(); ++t) {
      const infospace::Decision& d = run.decisions[t];
      const auto [row, col] = io::cell_row_col(d.cell, grid);
      char line[128];
      std::snprintf(line, sizeof line, "%3zu %6lld  (%3d, %3d)  %10.6g  %10.6g\n", t + 1,
                    static_cast<long long>(d.cell), row, col, session.prior_variance()(d.cell), d.gain);
      std::cout << line;
    }
    std::cout << "log|Lambda|: prior " << format(run.log_det_prior) << ", posterior " << format(run.log_det_posterior)
              << " (gain " << format(run.log_det_posterior - run.log_det_prior) << ")\n";
    std::cout << "mean variance: prior " << format(session.prior_variance().mean()) << ", posterior "
              << format(run.posterior_variance.mean()) << "\n";
    if (!exact_cells.empty()) {
      std::cout << "with " << weights_kind << " weights the conservative decisions "
                << (exact_cells == chosen ? "agree" : "DIFFER") << " with the exact ones\n";
    }
    std::cout << "time of the " << sensors << " decisions: " << format(run.time_s) << " s\n";
    if (!svg_path.empty()) std::cout << "heat map: " << svg_path << "\n";
    if (!beacons_out.empty()) std::cout << "scenario with " << sensors << " beacons: " << beacons_out << "\n";
    return kExitOk;
  });
}

}  // namespace sextant::cli
