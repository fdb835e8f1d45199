#include "sextant/beacon/mission_codec.hpp"

#include "sextant/link/wire.hpp"

namespace sextant::beacon {
namespace {

void put(link::ByteWriter& w, const Point2& p) {
  w.f64(p.x);
  w.f64(p.y);
}

// Reads field by field; the first failure (bytes run out, a value out of
// range) is kept with the field it happened in, and later reads do nothing.
class Checker {
 public:
  explicit Checker(std::span<const std::uint8_t> bytes) : r_(bytes) {}

  [[nodiscard]] bool failed() const { return !check_.ok; }
  [[nodiscard]] firmware::MissionCheck result() {
    if (check_.ok && !r_.finished()) fail(MissionField::size);
    return check_;
  }

  void fail(MissionField f, std::uint16_t index = firmware::kNoFieldIndex) {
    if (!check_.ok) return;
    check_.ok = false;
    check_.field = static_cast<std::uint16_t>(f);
    check_.index = index;
  }

  // A count of entries, within the table and the capacity.
  std::size_t count(MissionField f, std::size_t capacity) {
    const std::uint8_t n = r_.u8();
    if (!r_.ok()) fail(MissionField::size);
    if (failed()) return 0;
    if (!within(f, n) || n > capacity) fail(f);
    return failed() ? 0 : n;
  }
  double number(MissionField f, std::uint16_t index = firmware::kNoFieldIndex) {
    const double x = r_.f64();
    if (!r_.ok()) fail(MissionField::size);
    if (!failed() && !within(f, x)) fail(f, index);
    return x;
  }
  Point2 point(MissionField f, std::uint16_t index = firmware::kNoFieldIndex) {
    const double x = number(f, index);
    const double y = number(f, index);
    return {x, y};
  }
  std::uint32_t integer(MissionField f) {
    const std::uint32_t v = r_.u32();
    if (!r_.ok()) fail(MissionField::size);
    if (!failed() && !within(f, static_cast<double>(v))) fail(f);
    return v;
  }
  std::uint8_t byte(MissionField f) {
    const std::uint8_t v = r_.u8();
    if (!r_.ok()) fail(MissionField::size);
    if (!failed() && !within(f, v)) fail(f);
    return v;
  }

 private:
  link::ByteReader r_;
  firmware::MissionCheck check_{};
};

}  // namespace

std::size_t encode_mission(const Scenario& m, std::span<std::uint8_t> out) {
  const BeaconParams& p = m.model;
  link::ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(p.beacons.size()));
  for (const Point2& b : p.beacons) put(w, b);
  w.u8(static_cast<std::uint8_t>(p.obstacles.size()));
  for (const Obstacle& o : p.obstacles) {
    put(w, o.center);
    w.f64(o.radius);
    w.f64(o.penalty);
  }
  put(w, p.goal);
  w.f64(p.reward_scale);
  w.f64(p.goal_epsilon);
  w.f64(p.motion_noise_var);
  w.u8(static_cast<std::uint8_t>(p.noise_law));
  w.f64(p.noise_base_var);
  w.u8(static_cast<std::uint8_t>(p.actions.size()));
  for (const Point2& a : p.actions) put(w, a);
  w.f64(p.discount);
  put(w, m.initial_mean);
  for (const auto& row : m.initial_cov) {
    for (const double x : row) w.f64(x);
  }
  put(w, m.true_start);
  w.u32(static_cast<std::uint32_t>(m.steps));
  w.f64(m.goal_radius);
  return w.ok() ? w.size() : 0;
}

firmware::MissionCheck decode_mission(std::uint8_t format, std::span<const std::uint8_t> bytes,
                                      const MissionCapacity& capacity, Scenario& out) {
  Checker c(bytes);
  if (format != kMissionFormat) {
    c.fail(MissionField::format);
    return c.result();
  }
  Scenario m;
  BeaconParams& p = m.model;
  p.beacons.clear();
  p.obstacles.clear();
  p.actions.clear();
  const std::size_t beacons = c.count(MissionField::beacons, capacity.beacons);
  for (std::size_t i = 0; i < beacons; ++i) {
    (void)p.beacons.push_back(c.point(MissionField::beacon, static_cast<std::uint16_t>(i)));
  }
  const std::size_t obstacles = c.count(MissionField::obstacles, capacity.obstacles);
  for (std::size_t i = 0; i < obstacles; ++i) {
    const auto index = static_cast<std::uint16_t>(i);
    Obstacle o;
    o.center = c.point(MissionField::obstacle_center, index);
    o.radius = c.number(MissionField::obstacle_radius, index);
    o.penalty = c.number(MissionField::obstacle_penalty, index);
    (void)p.obstacles.push_back(o);
  }
  p.goal = c.point(MissionField::goal_position);
  p.reward_scale = c.number(MissionField::goal_reward_scale);
  p.goal_epsilon = c.number(MissionField::goal_epsilon);
  p.motion_noise_var = c.number(MissionField::motion_noise_var);
  p.noise_law = static_cast<NoiseLaw>(c.byte(MissionField::noise_law));
  p.noise_base_var = c.number(MissionField::noise_base_var);
  const std::size_t actions = c.count(MissionField::actions, capacity.actions);
  for (std::size_t i = 0; i < actions; ++i) {
    (void)p.actions.push_back(c.point(MissionField::action, static_cast<std::uint16_t>(i)));
  }
  p.discount = c.number(MissionField::discount);
  m.initial_mean = c.point(MissionField::initial_mean);
  for (auto& row : m.initial_cov) {
    for (double& x : row) x = c.number(MissionField::initial_cov);
  }
  m.true_start = c.point(MissionField::true_start);
  m.steps = static_cast<int>(c.integer(MissionField::steps));
  m.goal_radius = c.number(MissionField::goal_radius);
  const firmware::MissionCheck check = c.result();
  if (!check.ok) return check;
  double l[2][2];
  if (!cholesky2(m.initial_cov, l)) {
    c.fail(MissionField::initial_cov);
    return c.result();
  }
  // Every field passed its range; what the model itself requires follows from those.
  if (validate(m) != Status::ok) {
    c.fail(MissionField::none);
    return c.result();
  }
  out = m;
  return check;
}

MissionField over_capacity(const Scenario& m, const MissionCapacity& capacity) {
  if (m.model.beacons.size() > capacity.beacons) return MissionField::beacons;
  if (m.model.obstacles.size() > capacity.obstacles) return MissionField::obstacles;
  if (m.model.actions.size() > capacity.actions) return MissionField::actions;
  return MissionField::none;
}

}  // namespace sextant::beacon
