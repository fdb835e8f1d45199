#pragma once
// Laser Tag (Somani, Ye, Hsu & Lee, "DESPOT: Online POMDP Planning with
// Regularization", NIPS 2013; DESPOT's benchmark), against the model
// interface (sextant/model/generative_model.hpp). The conventions are those
// of DESPOT's LaserTag (AdaCompNUS/despot, examples/cpp_models/tag), in this
// project's own code:
//
// - A 7 x 11 grid (x east 0..10, y north 0..6) with 8 obstacle cells. The
//   robot knows its own cell; an opponent hides in an unknown cell.
// - Actions 0 north, 1 east, 2 south, 3 west (a move into an obstacle or off
//   the grid leaves the robot where it is) and 4 tag. Every move costs 1;
//   tagging the opponent's cell pays +10 and ends the problem, tagging any
//   other cell costs 10.
// - The opponent runs away, decided from both cells before the robot's
//   move: with probability 0.4 one step away in x (0.2 each way when the
//   columns agree), 0.4 one step away in y (0.2 each way when the rows
//   agree), 0.2 it stays; a step into an obstacle or off the grid stays.
// - After every action the robot's laser reads eight beams (north, east,
//   south, west, then the diagonals north-east, south-east, south-west,
//   north-west). A beam's range is the distance, d cells (d sqrt 2 on a
//   diagonal), to the first cell that is off the grid, an obstacle or the
//   opponent's; it reads floor(range - |e|), e ~ N(0, 2.5^2), and 0 below 0.
//   On the opponent's cell every beam reads kSameCell.
// - Discount 0.95.
//
// DESPOT draws its 8 obstacles at random from its own generator; this model
// fixes them (kObstacleCells), so published figures for Laser Tag are for a
// different map of the same kind.
//
// Termination is an absorbing state (`done`) whose reward is 0 and whose
// every beam reads kSameCell, as for LightDark1D.
#include <array>
#include <cstdint>
#include <limits>

#include "sextant/base/random.hpp"
#include "sextant/model/generative_model.hpp"
#include "sextant/model/knowledge.hpp"

namespace sextant::laser_tag {

inline constexpr int kColumns = 11;
inline constexpr int kRows = 7;
inline constexpr int kObstacles = 8;
inline constexpr int kFreeCells = kColumns * kRows - kObstacles;  // 69

struct Cell {
  int x;
  int y;
};
inline constexpr std::array<Cell, kObstacles> kObstacleCells = {
    {{1, 5}, {2, 1}, {3, 4}, {5, 2}, {5, 5}, {7, 1}, {8, 4}, {9, 2}}};

// Cells by index y * kColumns + x (x, y inside the grid).
inline constexpr std::size_t kCells = std::size_t{kColumns} * std::size_t{kRows};
constexpr std::size_t cell_index(int x, int y) {
  return static_cast<std::size_t>(y) * std::size_t{kColumns} + static_cast<std::size_t>(x);
}

// Which cells are free.
inline constexpr std::array<bool, kCells> kFreeMap = [] {
  std::array<bool, kCells> map{};
  map.fill(true);
  for (const Cell& c : kObstacleCells) map[cell_index(c.x, c.y)] = false;
  return map;
}();

inline constexpr int kNorth = 0;
inline constexpr int kEast = 1;
inline constexpr int kSouth = 2;
inline constexpr int kWest = 3;
inline constexpr int kTag = 4;
inline constexpr int kActions = 5;

inline constexpr int kBeams = 8;
inline constexpr std::array<int, kBeams> kBeamDx = {0, 1, 0, -1, 1, 1, -1, -1};
inline constexpr std::array<int, kBeams> kBeamDy = {1, 0, -1, 0, 1, -1, -1, 1};
// The farthest a beam reaches, in cells: across the grid's width.
inline constexpr int kMaxBeamCells = kColumns;

// For each cell and beam, the cells to the first one off the grid or on an
// obstacle (at least 1).
inline constexpr std::array<std::array<std::uint8_t, kBeams>, kCells> kWallCells = [] {
  std::array<std::array<std::uint8_t, kBeams>, kCells> cells{};
  for (int y = 0; y < kRows; ++y) {
    for (int x = 0; x < kColumns; ++x) {
      for (int k = 0; k < kBeams; ++k) {
        int d = 1;
        for (;; ++d) {
          const int cx = x + d * kBeamDx[static_cast<std::size_t>(k)],
                    cy = y + d * kBeamDy[static_cast<std::size_t>(k)];
          if (cx < 0 || cy < 0 || cx >= kColumns || cy >= kRows || !kFreeMap[cell_index(cx, cy)]) {
            break;
          }
        }
        cells[cell_index(x, y)][static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(d);
      }
    }
  }
  return cells;
}();
// Readings 0 .. kMaxReadings - 1 (a range of d cells has ceil(d) of them).
inline constexpr int kMaxReadings = kMaxBeamCells;

inline constexpr double kMoveReward = -1.0;
inline constexpr double kTagReward = 10.0;
inline constexpr double kLaserSigma = 2.5;
inline constexpr double kDiscount = 0.95;
inline constexpr std::uint8_t kSameCell = 255;  // every beam's reading on the opponent's cell

// The robot's and the opponent's cells, and whether the opponent was tagged.
// Plain bytes, no padding.
struct State {
  std::uint8_t rx = 0, ry = 0;
  std::uint8_t ox = 0, oy = 0;
  std::uint8_t done = 0;
};

struct Observation {
  std::array<std::uint8_t, kBeams> reading{};
};

// The table of a beam's reading distribution, log P(reading r | d cells),
// for axis and diagonal beams; built at construction (laser_tag_model.cpp)
// by portable arithmetic, so the weights are the same bits on every target.
struct ReadingTable {
  // [diagonal][d][r], d = 1 .. kMaxBeamCells, r < buckets[diagonal][d].
  std::array<std::array<std::array<double, kMaxReadings + 1>, kMaxBeamCells + 1>, 2> log_p{};
  std::array<std::array<int, kMaxBeamCells + 1>, 2> buckets{};
};
ReadingTable make_reading_table();

class LaserTagModel {
 public:
  using State = laser_tag::State;
  using Observation = laser_tag::Observation;
  // The opponent's move: one of five equally likely outcomes (0, 1: the x
  // part, 2, 3: the y part, 4: stay).
  using Noise = int;

  LaserTagModel();

  constexpr int num_actions() const { return kActions; }
  constexpr double discount() const { return kDiscount; }

  static constexpr bool free(int x, int y) {
    if (x < 0 || y < 0 || x >= kColumns || y >= kRows) return false;
    return kFreeMap[cell_index(x, y)];
  }
  // Free cell i (0 .. kFreeCells - 1), row by row from the south-west.
  static constexpr Cell free_cell(int i) {
    for (int y = 0; y < kRows; ++y) {
      for (int x = 0; x < kColumns; ++x) {
        if (free(x, y) && i-- == 0) return {x, y};
      }
    }
    return {0, 0};
  }
  static constexpr bool same_cell(const State& x) { return x.rx == x.ox && x.ry == x.oy; }
  static constexpr bool terminal(const State& x) { return x.done != 0; }

  Noise draw_noise(const RandomStream& stream, std::uint32_t index) const {
    return static_cast<Noise>(stream.below(index, 5));
  }

  State apply(const State& x, int a, Noise noise) const {
    if (x.done != 0) return x;
    State next = x;
    if (a == kTag && same_cell(x)) {
      next.done = 1;
      return next;
    }
    // The opponent's step, from both cells before the robot moves.
    int ox = x.ox, oy = x.oy;
    if (noise == 0 || noise == 1) {
      const int dx = x.ox == x.rx ? (noise == 0 ? 1 : -1) : (x.ox > x.rx ? 1 : -1);
      if (free(ox + dx, oy)) ox += dx;
    } else if (noise == 2 || noise == 3) {
      const int dy = x.oy == x.ry ? (noise == 2 ? 1 : -1) : (x.oy > x.ry ? 1 : -1);
      if (free(ox, oy + dy)) oy += dy;
    }
    next.ox = static_cast<std::uint8_t>(ox);
    next.oy = static_cast<std::uint8_t>(oy);
    if (a >= kNorth && a <= kWest) {
      const int rx = x.rx + kBeamDx[static_cast<std::size_t>(a)];
      const int ry = x.ry + kBeamDy[static_cast<std::size_t>(a)];
      if (free(rx, ry)) {
        next.rx = static_cast<std::uint8_t>(rx);
        next.ry = static_cast<std::uint8_t>(ry);
      }
    }
    return next;
  }

  State step(const State& x, int a, const RandomStream& stream, std::uint32_t index) const {
    return apply(x, a, draw_noise(stream, index));
  }

  // Cells until beam k leaves the grid or meets an obstacle or the opponent
  // (1 when the next cell already does): the walls' distance from the
  // robot's cell (kWallCells), shortened when the opponent stands on the
  // beam before it.
  static constexpr int beam_cells(const State& x, int k) {
    const int walls = kWallCells[cell_index(x.rx, x.ry)][static_cast<std::size_t>(k)];
    const int dx = kBeamDx[static_cast<std::size_t>(k)], dy = kBeamDy[static_cast<std::size_t>(k)];
    const int ex = static_cast<int>(x.ox) - static_cast<int>(x.rx),
              ey = static_cast<int>(x.oy) - static_cast<int>(x.ry);
    // The opponent is on the beam at distance t > 0 when (ex, ey) = t (dx, dy).
    const int t = dx != 0 ? ex * dx : ey * dy;
    if (t > 0 && t < walls && ex == t * dx && ey == t * dy) return t;
    return walls;
  }

  // Eight beams from sub-stream `index` of the stream: beam k's noise is
  // normal k of it (four normal pairs).
  Observation sample_observation(const State& x_next, int /*a*/, const RandomStream& stream,
                                 std::uint32_t index) const {
    Observation z;
    if (x_next.done != 0 || same_cell(x_next)) {
      z.reading.fill(kSameCell);
      return z;
    }
    const RandomStream beams = stream.derive(index, kBeamStreamTag);
    for (int pair = 0; pair < kBeams / 2; ++pair) {
      const std::array<double, 2> e = beams.normal_pair(static_cast<std::uint32_t>(pair));
      for (int lane = 0; lane < 2; ++lane) {
        const int k = 2 * pair + lane;
        z.reading[static_cast<std::size_t>(k)] = reading_of(beam_range(x_next, k), e[static_cast<std::size_t>(lane)]);
      }
    }
    return z;
  }

  double log_observation(const Observation& z, const State& x_next, int /*a*/) const {
    const bool same = x_next.done != 0 || same_cell(x_next);
    if (same || z.reading[0] == kSameCell) {
      for (const std::uint8_t r : z.reading) {
        if ((r == kSameCell) != same) return -std::numeric_limits<double>::infinity();
      }
      return 0.0;
    }
    double sum = 0.0;
    for (int k = 0; k < kBeams; ++k) {
      const int diagonal = k >= 4 ? 1 : 0;
      const int d = beam_cells(x_next, k);
      const int r = z.reading[static_cast<std::size_t>(k)];
      if (r >= table_.buckets[static_cast<std::size_t>(diagonal)][static_cast<std::size_t>(d)]) {
        return -std::numeric_limits<double>::infinity();
      }
      sum += table_.log_p[static_cast<std::size_t>(diagonal)][static_cast<std::size_t>(d)][static_cast<std::size_t>(r)];
    }
    return sum;
  }

  constexpr double reward(const State& x, int a) const {
    if (x.done != 0) return 0.0;
    if (a == kTag) return same_cell(x) ? kTagReward : -kTagReward;
    return kMoveReward;
  }
  constexpr bool state_only_reward() const { return false; }
  constexpr double max_abs_reward() const { return kTagReward; }

  // The value with the opponent's cell known and the grid free of
  // obstacles: m = |dx| + |dy| moves at -1, then the tag's +10,
  //     U(x) = -(1 - gamma^m) / (1 - gamma) + 10 gamma^m.
  // The opponent never shortens the Manhattan distance (it steps away, or
  // stays), and a move shortens it by at most one, so no policy tags sooner:
  // U(x) >= V*(x) for a known state.
  double known_value(const State& x) const { return x.done != 0 ? 0.0 : known_value_at(manhattan(x)); }
  // U for a Manhattan distance m.
  double known_value_at(int m) const {
    return -(1.0 - gamma_pow_[static_cast<std::size_t>(m)]) / (1.0 - kDiscount) +
           kTagReward * gamma_pow_[static_cast<std::size_t>(m)];
  }

  static constexpr int manhattan(const State& x) {
    const int dx = x.rx > x.ox ? x.rx - x.ox : x.ox - x.rx;
    const int dy = x.ry > x.oy ? x.ry - x.oy : x.oy - x.ry;
    return dx + dy;
  }

  const ReadingTable& reading_table() const { return table_; }
  // A beam's range in cell lengths: d, or d sqrt 2 on a diagonal.
  static double beam_range(const State& x, int k) {
    const double d = static_cast<double>(beam_cells(x, k));
    return k >= 4 ? d * kSqrt2 : d;
  }
  // floor(range - |sigma e|), at least 0: a reading below kSameCell.
  static std::uint8_t reading_of(double range, double e) {
    const double noisy = range - (e < 0.0 ? -e : e) * kLaserSigma;
    if (!(noisy >= 1.0)) return 0;
    return static_cast<std::uint8_t>(static_cast<int>(noisy));  // truncation is floor for noisy >= 1
  }

  static constexpr double kSqrt2 = 1.4142135623730951;  // the double nearest to sqrt 2
  static constexpr std::uint32_t kBeamStreamTag = 0x1A5E2u;

 private:
  ReadingTable table_;
  std::array<double, kColumns + kRows + 1> gamma_pow_{};
};

// Laser Tag with a frontier value: h(x) = (U(x) - r0(x)) / gamma, r0 the
// leaf's best reward for a known state (+10 for the tag on the opponent's
// cell, -1 for a move elsewhere), so that the leaf's max_a r(b_d, a) +
// gamma E[h] is exactly U for a known state and is not counted twice
// (docs/laser-tag.md). Under a belief that mixes cells it is a QMDP-like
// estimate, not a bound.
class LaserTagWithKnownValue : public LaserTagModel {
 public:
  double terminal_value(const State& x) const {
    if (x.done != 0) return 0.0;
    return value_after(manhattan(x));
  }
  // h depends on the state through the Manhattan distance m alone (0 to
  // kColumns + kRows - 2), and is 0 at the end: its range is over those.
  model::ValueRange terminal_value_range() const {
    model::ValueRange range{0.0, 0.0};
    for (int m = 0; m <= kColumns + kRows - 2; ++m) {
      const double h = value_after(m);
      range.lo = h < range.lo ? h : range.lo;
      range.hi = h > range.hi ? h : range.hi;
    }
    return range;
  }

 private:
  double value_after(int m) const {
    const double r0 = m == 0 ? kTagReward : kMoveReward;
    return (known_value_at(m) - r0) / kDiscount;
  }
};

}  // namespace sextant::laser_tag
