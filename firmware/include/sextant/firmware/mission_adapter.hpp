#pragma once
// What an application supplies to run on the firmware's mission loop: its
// model, the type its sensor delivers, and the few decisions that only it can
// make (docs/adding-a-model.md, "From a model to a firmware image"). The
// loop itself (firmware/mission_loop.hpp) is the same for every application.
//
// An adapter A provides:
//   using Model = ...;    a model::GenerativeModel
//   using Reading = ...;  the sensor's value type (plain, fixed size)
//   static constexpr int kNumVerdicts;  gate verdicts; 0 means accepted
//   const Model& model() const;
//   Status validate() const;           the application's settings, before anything runs
//   void reset();                      a new mission starts (the gate forgets its history)
//   template <size_t N> Status sample_initial_belief(size_t n, uint64_t seed, ParticleBelief<State, N>&) const;
//   template <class Belief> uint8_t gate(const hal::Reading<Reading>&, const Belief& predicted,
//                                        uint64_t now_us, bool holding);
//       screens one reading against the predicted belief; 0 accepts it. A
//       gate that accepts everything valid and finite is a correct start.
//   Model::Observation observation(const Reading&) const;  the model's view of an accepted reading
//   template <class Belief> bool done(const Belief&) const; the goal test (false: never done)
//   template <class Belief> std::array<double, hal::kSummarySize> summary(const Belief&) const;
//       what the telemetry reports of the belief (e.g. the mean position and spread)
//   static const char* verdict_name(uint8_t);
//   static constexpr int kMaxActions;  optional: the most actions the
//       application's models have, checked against each profile's capacity
//
// Optional, for missions uploaded over the link (link/mission_upload.hpp;
// an image whose application has none answers every upload "not supported"):
//   using Mission = ...;            what one mission is (plain, fixed size)
//   using MissionCapacity = ...;    how much of it a firmware profile holds
//   static MissionCheck decode_mission(uint8_t format, span<const uint8_t> bytes,
//                                      const MissionCapacity&, Mission& out);
//       decodes and checks every field; on a refusal names the field
//   void use_mission(const Mission&);  flies this mission from the next start
//                                      (it must outlive the adapter's use of it)
// and the firmware profile a `static constexpr MissionCapacity kMissionCapacity`.
#include <concepts>
#include <cstdint>
#include <span>

#include "sextant/base/status.hpp"
#include "sextant/hal/sensor.hpp"
#include "sextant/model/generative_model.hpp"

namespace sextant::firmware {

// The application's verdict on an uploaded mission: the field it refused
// (an id of the application's table) and which element of an array field.
inline constexpr std::uint16_t kNoFieldIndex = 0xFFFFu;
struct MissionCheck {
  bool ok = true;
  std::uint16_t field = 0;
  std::uint16_t index = kNoFieldIndex;
};

template <typename A>
concept MissionAdapter = requires(const A& a, A& mutable_a, const typename A::Reading& value) {
  typename A::Model;
  typename A::Reading;
  requires model::GenerativeModel<typename A::Model>;
  requires model::PlainValue<typename A::Reading>;
  requires A::kNumVerdicts >= 1;
  { a.model() } -> std::same_as<const typename A::Model&>;
  { a.validate() } -> std::same_as<Status>;
  {mutable_a.reset()};
  { a.observation(value) } -> std::same_as<typename A::Model::Observation>;
  { A::verdict_name(std::uint8_t{0}) } -> std::convertible_to<const char*>;
};

// A firmware profile whose application takes uploaded missions.
template <typename F>
concept TakesMissions = requires(typename F::Adapter& adapter, const typename F::Adapter::Mission& mission,
                                 typename F::Adapter::Mission& out, std::span<const std::uint8_t> bytes) {
  typename F::Adapter::Mission;
  typename F::Adapter::MissionCapacity;
  { F::kMissionCapacity } -> std::convertible_to<typename F::Adapter::MissionCapacity>;
  { F::Adapter::decode_mission(std::uint8_t{0}, bytes, F::kMissionCapacity, out) } -> std::same_as<MissionCheck>;
  {adapter.use_mission(mission)};
};

}  // namespace sextant::firmware
