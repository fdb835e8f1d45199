// Every planner with every profile, and the mission code around them,
// compiled under the embedded flags of core/ and firmware/ (no exceptions,
// no RTTI) and the project's warnings. The planners are header-only, and the
// libraries' own .cpp files instantiate few of them, so without this a throw,
// a typeid or a dynamic_cast in a planner header would only ever meet
// compilers with exceptions on (the host tool and the tests). Compiled, never
// linked: the object library is part of every build.
#include <cstddef>

#include "sextant/base/deadline.hpp"
#include "sextant/beacon/beacon_model.hpp"
#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/firmware/link_runner.hpp"
#include "sextant/firmware/mission_loop.hpp"
#include "sextant/pomdp/exact_adaptive.hpp"
#include "sextant/pomdp/exact_profiles.hpp"
#include "sextant/pomdp/tabular_generative.hpp"
#include "sextant/sparse/adaptive_planner.hpp"
#include "sextant/sparse/focused_planner.hpp"
#include "sextant/sparse/full_planner.hpp"
#include "sextant/sparse/profile_default.hpp"
#include "sextant/sparse/profile_mcu.hpp"
#include "sextant/sparse/replanning_loop.hpp"

#if defined(__cpp_exceptions) || defined(__GXX_RTTI)
#error "this file must be compiled with the embedded flags (-fno-exceptions -fno-rtti)"
#endif

namespace sextant::embedded_check {

// Both entry points of both sparse planners, from a root belief of RootSize particles.
template <class Model, class Profile, std::size_t RootSize>
void plan_all(const Model& model, const sparse::ParticleBelief<typename Model::State, RootSize>& root,
              const sparse::SparseParams& params, const Deadline& deadline,
              sparse::FullSparsePlanner<Model, Profile>& full,
              sparse::AdaptiveSparsePlanner<Model, Profile>& adaptive) {
  (void)full.plan(model, root, params);
  (void)full.plan(model, root, params, deadline);
  (void)full.weight_failures();
  (void)adaptive.plan(model, root, params);
  (void)adaptive.plan(model, root, params, deadline, nullptr);
  (void)adaptive.iterations();
  (void)adaptive.weight_failures();
  (void)adaptive.pool_high_water();
}

// Both entry points of the focused planner.
template <class Model, class Profile, std::size_t RootSize>
void plan_focused(const Model& model, const sparse::ParticleBelief<typename Model::State, RootSize>& root,
                  const sparse::SparseParams& params, const Deadline& deadline,
                  sparse::FocusedSparsePlanner<Model, Profile>& focused) {
  (void)focused.plan(model, root, params);
  (void)focused.plan(model, root, params, deadline);
  (void)focused.stats();
  (void)focused.weight_failures();
}

}  // namespace sextant::embedded_check

namespace sextant {

// The exact planner, both profiles.
template class exact::AdaptiveExactPlanner<exact::HostProfile>;
template class exact::AdaptiveExactPlanner<exact::TestProfile>;

// The sparse planners: {beacon, tabular} model x {default, MCU} profile.
template class sparse::FullSparsePlanner<beacon::BeaconModel, sparse::DefaultProfile>;
template class sparse::FullSparsePlanner<beacon::BeaconModel, sparse::McuProfile>;
template class sparse::FullSparsePlanner<TabularGenerative, sparse::DefaultProfile>;
template class sparse::FullSparsePlanner<TabularGenerative, sparse::McuProfile>;
template class sparse::AdaptiveSparsePlanner<beacon::BeaconModel, sparse::DefaultProfile>;
template class sparse::AdaptiveSparsePlanner<beacon::BeaconModel, sparse::McuProfile>;
template class sparse::AdaptiveSparsePlanner<TabularGenerative, sparse::DefaultProfile>;
template class sparse::AdaptiveSparsePlanner<TabularGenerative, sparse::McuProfile>;

// plan(), a member template, from roots of the profile's size and of the firmware filters' sizes.
template void
embedded_check::plan_all<beacon::BeaconModel, sparse::DefaultProfile, sparse::DefaultProfile::kMaxParticles>(
    const beacon::BeaconModel&, const sparse::ParticleBelief<beacon::Point2, sparse::DefaultProfile::kMaxParticles>&,
    const sparse::SparseParams&, const Deadline&,
    sparse::FullSparsePlanner<beacon::BeaconModel, sparse::DefaultProfile>&,
    sparse::AdaptiveSparsePlanner<beacon::BeaconModel, sparse::DefaultProfile>&);
template void embedded_check::plan_all<beacon::BeaconModel, sparse::McuProfile, sparse::McuProfile::kMaxParticles>(
    const beacon::BeaconModel&, const sparse::ParticleBelief<beacon::Point2, sparse::McuProfile::kMaxParticles>&,
    const sparse::SparseParams&, const Deadline&, sparse::FullSparsePlanner<beacon::BeaconModel, sparse::McuProfile>&,
    sparse::AdaptiveSparsePlanner<beacon::BeaconModel, sparse::McuProfile>&);
template void
embedded_check::plan_all<TabularGenerative, sparse::DefaultProfile, sparse::DefaultProfile::kMaxParticles>(
    const TabularGenerative&,
    const sparse::ParticleBelief<TabularGenerative::State, sparse::DefaultProfile::kMaxParticles>&,
    const sparse::SparseParams&, const Deadline&, sparse::FullSparsePlanner<TabularGenerative, sparse::DefaultProfile>&,
    sparse::AdaptiveSparsePlanner<TabularGenerative, sparse::DefaultProfile>&);
template void embedded_check::plan_all<TabularGenerative, sparse::McuProfile, sparse::McuProfile::kMaxParticles>(
    const TabularGenerative&,
    const sparse::ParticleBelief<TabularGenerative::State, sparse::McuProfile::kMaxParticles>&,
    const sparse::SparseParams&, const Deadline&, sparse::FullSparsePlanner<TabularGenerative, sparse::McuProfile>&,
    sparse::AdaptiveSparsePlanner<TabularGenerative, sparse::McuProfile>&);

// The replanning loop and the firmware's mission loop, on the beacon
// application, with either planner of either firmware profile.
template class sparse::ReplanningLoop<beacon::BeaconModel, beacon::McuFirmware::Planner,
                                      beacon::McuFirmware::kMaxFilterParticles>;
template class sparse::ReplanningLoop<beacon::BeaconModel, beacon::DefaultFirmware::Planner,
                                      beacon::DefaultFirmware::kMaxFilterParticles>;
template class sparse::ReplanningLoop<beacon::BeaconModel,
                                      sparse::FullSparsePlanner<beacon::BeaconModel, sparse::McuProfile>,
                                      beacon::McuFirmware::kMaxFilterParticles>;
template class sparse::ReplanningLoop<beacon::BeaconModel,
                                      sparse::FullSparsePlanner<beacon::BeaconModel, sparse::DefaultProfile>,
                                      beacon::DefaultFirmware::kMaxFilterParticles>;
template class firmware::MissionLoop<beacon::MissionAdapter, beacon::McuFirmware::Planner,
                                     beacon::McuFirmware::kMaxFilterParticles>;
template class firmware::MissionLoop<beacon::MissionAdapter, beacon::DefaultFirmware::Planner,
                                     beacon::DefaultFirmware::kMaxFilterParticles>;
template class firmware::MissionLoop<beacon::MissionAdapter,
                                     sparse::FullSparsePlanner<beacon::BeaconModel, sparse::McuProfile>,
                                     beacon::McuFirmware::kMaxFilterParticles>;
template class firmware::MissionLoop<beacon::MissionAdapter,
                                     sparse::FullSparsePlanner<beacon::BeaconModel, sparse::DefaultProfile>,
                                     beacon::DefaultFirmware::kMaxFilterParticles>;
// The focused planner: {beacon, tabular} x {default, MCU}, plan() and the mission loop.
template class sparse::FocusedSparsePlanner<beacon::BeaconModel, sparse::DefaultProfile>;
template class sparse::FocusedSparsePlanner<beacon::BeaconModel, sparse::McuProfile>;
template class sparse::FocusedSparsePlanner<TabularGenerative, sparse::DefaultProfile>;
template class sparse::FocusedSparsePlanner<TabularGenerative, sparse::McuProfile>;
template void
embedded_check::plan_focused<beacon::BeaconModel, sparse::DefaultProfile, sparse::DefaultProfile::kMaxParticles>(
    const beacon::BeaconModel&, const sparse::ParticleBelief<beacon::Point2, sparse::DefaultProfile::kMaxParticles>&,
    const sparse::SparseParams&, const Deadline&,
    sparse::FocusedSparsePlanner<beacon::BeaconModel, sparse::DefaultProfile>&);
template void embedded_check::plan_focused<beacon::BeaconModel, sparse::McuProfile, sparse::McuProfile::kMaxParticles>(
    const beacon::BeaconModel&, const sparse::ParticleBelief<beacon::Point2, sparse::McuProfile::kMaxParticles>&,
    const sparse::SparseParams&, const Deadline&,
    sparse::FocusedSparsePlanner<beacon::BeaconModel, sparse::McuProfile>&);
template void embedded_check::plan_focused<TabularGenerative, sparse::McuProfile, sparse::McuProfile::kMaxParticles>(
    const TabularGenerative&,
    const sparse::ParticleBelief<TabularGenerative::State, sparse::McuProfile::kMaxParticles>&,
    const sparse::SparseParams&, const Deadline&, sparse::FocusedSparsePlanner<TabularGenerative, sparse::McuProfile>&);
template class firmware::MissionLoop<beacon::MissionAdapter,
                                     sparse::FocusedSparsePlanner<beacon::BeaconModel, sparse::McuProfile>,
                                     beacon::McuFirmware::kMaxFilterParticles>;
template class sparse::ReplanningLoop<beacon::BeaconModel,
                                      sparse::FocusedSparsePlanner<beacon::BeaconModel, sparse::DefaultProfile>,
                                      beacon::DefaultFirmware::kMaxFilterParticles>;
template class firmware::LinkRunner<beacon::McuFirmware>;
template class firmware::LinkRunner<beacon::DefaultFirmware>;

}  // namespace sextant
