// The mission loop with the plain model adapter on a board whose world is the
// model (firmware/model_adapter.hpp, firmware/model_world.hpp), on Tiger: the
// loop any new application flies first. No heap during the mission, the same
// actions for the same seed, and the world's rewards are the model's.
#include <doctest/doctest.h>

#include <array>

#include "alloc_guard.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/firmware/model_adapter.hpp"
#include "sextant/firmware/model_world.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_mcu.hpp"
#include "sextant/tiger/tiger_model.hpp"

using namespace sextant;

namespace {

struct Uniform {
  int operator()(const RandomStream& stream, std::uint32_t i) const { return static_cast<int>(stream.below(i, 2)); }
};
using Adapter = firmware::ModelAdapter<tiger::TigerModel, Uniform>;
using Planner = sparse::FullSparsePlanner<tiger::TigerModel, sparse::McuProfile>;
using Loop = firmware::MissionLoop<Adapter, Planner, 32>;
constexpr int kSteps = 12;

struct Mission {
  std::array<int, kSteps> actions{};
  double total = 0.0;
};

Planner& planner() {
  static Planner p;
  return p;
}

Mission fly(std::uint64_t seed) {
  static const tiger::TigerModel model;
  Adapter adapter(model, Uniform{});
  firmware::ModelWorldBoard<tiger::TigerModel> board(model, tiger::kTigerRight, seed);
  firmware::MissionConfig config;
  config.planner.depth = 2;
  config.planner.obs_samples = 8;
  config.planner.particles = 16;
  config.filter_particles = 32;
  Loop loop(adapter, config, planner(), board.hal());
  REQUIRE(loop.start(seed) == Status::ok);
  Mission m;
  test::AllocationGuard guard;
  for (int k = 0; k < kSteps; ++k) {
    const tiger::TigerModel::State before = board.truth();
    const firmware::CycleReport r = loop.cycle();
    const auto w = board.advance();
    REQUIRE(r.mode == hal::LoopMode::acting);
    REQUIRE(w.acted);
    CHECK(w.reward == model.reward(before, w.action));
    m.actions[static_cast<std::size_t>(k)] = w.action;
    m.total += w.reward;
  }
  CHECK(guard.allocations() == 0);
  CHECK(board.last_record().step == kSteps - 1);
  return m;
}

}  // namespace

TEST_CASE("a model-world mission is reproducible, heap-free, and listens before it opens") {
  const Mission a = fly(11);
  const Mission b = fly(11);
  CHECK(a.actions == b.actions);
  CHECK(a.total == b.total);
  // From the uniform belief one listen cannot justify opening (-46.9 < 2.3 at depth 2).
  CHECK(a.actions[0] == tiger::kListen);
  int opened = 0;
  for (const int action : a.actions) opened += action != tiger::kListen;
  CHECK(opened >= 1);  // over 12 steps it does open a door
  MESSAGE("tiger mission, seed 11: total reward " << a.total << ", doors opened " << opened);
}

TEST_CASE("the model world refuses an action the model does not have, and a flagged reading is not used") {
  static const tiger::TigerModel model;
  firmware::ModelWorldBoard<tiger::TigerModel> board(model, tiger::kTigerLeft, 3);
  CHECK(board.apply(3) == Status::invalid_argument);
  CHECK(board.apply(0) == Status::ok);
  Adapter adapter(model, Uniform{});
  hal::Reading<int> r;
  r.valid = false;
  sparse::ParticleBelief<int, 4> belief;
  CHECK(adapter.gate(r, belief, 0, false) == 1);
  r.valid = true;
  CHECK(adapter.gate(r, belief, 0, false) == 0);
  std::array<std::uint8_t, 8> bytes{};
  CHECK(Adapter::encode_reading(1, bytes) == sizeof(int));
  int z = 0;
  CHECK(Adapter::decode_reading(std::span<const std::uint8_t>(bytes.data(), sizeof(int)), z));
  CHECK(z == 1);
  CHECK_FALSE(Adapter::decode_reading(std::span<const std::uint8_t>(bytes.data(), sizeof(int) + 1), z));
}
