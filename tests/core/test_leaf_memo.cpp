// The engine's leaf memo (sparse/leaf_memo.hpp): a leaf whose observation an
// earlier leaf of the same propagated node drew takes that leaf's value, and
// that value is bit for bit what computing it gives; the failures it counts
// are the computation's. Checked on Tiger (two sounds: the memo hits) and on
// random tabular POMDPs, against the engine's own computation without the
// memo (the call with per-action outputs, which never reads it).
#include <doctest/doctest.h>

#include <cstdint>
#include <memory>

#include "same_value.hpp"
#include "sextant/pomdp/sample_b0.hpp"
#include "sextant/pomdp/tabular_generative.hpp"
#include "sextant/sparse/leaf_memo.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sextant/sparse/sparse_engine.hpp"
#include "sparse_params.hpp"
#include "tabular_problem.hpp"
#include "test_models.hpp"

using namespace sextant;
using namespace sextant::sparse;

namespace {

using Engine = SparseEngine<TabularGenerative, DefaultProfile>;

// Every leaf of every action at the root, once through the memo and once
// computed. With C = 12 leaves and two sounds, most of Tiger's leaves repeat
// an observation an earlier leaf of their action drew.
void compare_leaves(Engine& engine, const TabularGenerative& model,
                    const ParticleBelief<int, DefaultProfile::kMaxParticles>& root, const SparseParams& p) {
  const NoDeadline none;
  const Engine::Session session(engine);
  REQUIRE(engine.begin(model, p, none));
  engine.set_root(root);
  engine.prepare(0, kSparseRootKey);
  for (int a = 0; a < model.num_actions(); ++a) {
    engine.propagate_all(0, a);
    if (engine.state_only()) engine.cache_prop_rewards(0);
    for (int j = 0; j < p.obs_samples; ++j) {
      const std::uint64_t failures = engine.weight_failures();
      const LeafValue memo = engine.original_leaf(0, a, j, kSparseRootKey);
      const std::uint64_t memo_failures = engine.weight_failures() - failures;
      double per_action[DefaultProfile::kMaxActions] = {};
      const LeafValue computed = engine.original_leaf(0, a, j, kSparseRootKey, per_action);
      CAPTURE(a);
      CAPTURE(j);
      CHECK(test::same(memo.max, computed.max));
      CHECK(test::same(memo.min, computed.min));
      CHECK(memo_failures == engine.weight_failures() - failures - memo_failures);
    }
  }
}

}  // namespace

TEST_CASE("the leaf memo holds, replaces its oldest entry when full, and tells actions apart") {
  LeafMemo<int, double> memo;
  bool failed = true;
  CHECK(memo.find(0, 7, failed) == nullptr);
  for (int z = 0; z < LeafMemo<int, double>::kEntries; ++z) memo.add(0, z, 10.0 + z, z == 1);
  REQUIRE(memo.find(0, 1, failed) != nullptr);
  CHECK(*memo.find(0, 1, failed) == 11.0);
  CHECK(failed);
  CHECK(memo.find(1, 1, failed) == nullptr);  // another action's leaf
  memo.add(0, 99, 5.0, false);                // full: the oldest (z = 0) goes
  CHECK(memo.find(0, 0, failed) == nullptr);
  REQUIRE(memo.find(0, 99, failed) != nullptr);
  CHECK(*memo.find(0, 99, failed) == 5.0);
  CHECK_FALSE(failed);
  memo.clear();
  CHECK(memo.find(0, 99, failed) == nullptr);
}

TEST_CASE("a leaf the memo answers has the bits of the computed leaf (Tiger, random tabular POMDPs)") {
  auto engine = std::make_unique<Engine>();
  ParticleBelief<int, DefaultProfile::kMaxParticles> root;

  static const test::TabularProblem<2, 3, 2> tiger(test::kTiger);
  const TabularGenerative& model = tiger.model;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    sample_root_from_b0(tiger.storage.view(), 20, seed, root);
    compare_leaves(*engine, model, root, test::sparse_params(1, 12, 20, seed));
  }

  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const test::TabularProblem<6, 3, 4> problem(seed, 0.9);
    sample_root_from_b0(problem.storage.view(), 16, seed, root);
    compare_leaves(*engine, problem.model, root, test::sparse_params(1, 10, 16, seed * 7));
  }
}
