#pragma once
// What the baselines add for the problem beyond their own horizon, from a
// state with `steps_to_go` steps of the truncated problem left: the model's
// upper bound U(x, k) when it has one (model/knowledge.hpp), else its
// terminal value h(x) when it has one, else 0 (the finite-horizon problem
// the sparse planners solve without hooks).
#include "sextant/model/knowledge.hpp"

namespace sextant::baseline {

template <model::GenerativeModel Model>
double frontier_value(const Model& model, const typename Model::State& x, int steps_to_go) {
  if constexpr (model::HasUpperBound<Model>) {
    return model.upper_bound(x, steps_to_go);
  } else if constexpr (model::HasTerminalValue<Model>) {
    (void)steps_to_go;
    return model.terminal_value(x);
  } else {
    (void)model, (void)x, (void)steps_to_go;
    return 0.0;
  }
}

}  // namespace sextant::baseline
