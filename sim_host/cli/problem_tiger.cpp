// Tiger for `sextant plan`: the hand-written generative model of apps/tiger
// (the smallest example of the model interface), from the uniform belief.
#include "cli_common.hpp"
#include "plan_session.hpp"
#include "problems.hpp"
#include "sextant/tiger/tiger_model.hpp"

namespace sextant::cli {

int plan_tiger(const ProblemInput& input, const SparseCliOptions& o) {
  if (!input.pomdp.empty() || !input.scenario.empty()) {
    throw UsageError("--problem tiger: takes no --scenario or --pomdp (the model is fixed; see apps/tiger)");
  }
  const tiger::TigerModel model;
  // b0 uniform: the N particles split evenly, equally weighted (an odd N
  // puts the extra particle on tiger-left).
  sparse::ParticleBelief<int, Profile::kMaxParticles> root;
  const auto n = static_cast<std::size_t>(o.particles);
  root.set_size(n);
  for (std::size_t i = 0; i < n; ++i) {
    root.state(i) = static_cast<int>(i % 2);
    root.set_log_weight(i, 0.0);
  }
  (void)root.normalise();
  return plan_session(model, root, o);
}

}  // namespace sextant::cli
