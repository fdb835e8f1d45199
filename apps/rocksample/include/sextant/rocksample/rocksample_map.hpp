#pragma once
// The standard RockSample maps: grid size, start and rock positions as the
// benchmarks use them. Coordinates are (x, y) with x growing east (the exit
// is off the east edge) and y growing north, cell (0, 0) in the south-west.
//
// The positions are those of DESPOT's RockSample (AdaCompNUS/despot,
// examples/cpp_models/rock_sample/src/base/base_rock_sample.cpp, Init_7_8 and
// Init_11_11, which say they are equivalent to RockSample_7_8.pomdpx and
// RockSample_11_11.pomdpx, the files of the offline solvers' benchmarks): the
// published online figures of Ye et al. (JAIR 2017) are on these maps. The
// start is (0, n / 2).
#include <array>
#include <cstdint>

namespace sextant::rocksample {

struct Cell {
  std::uint8_t x = 0;
  std::uint8_t y = 0;
};

template <int K>
struct RockMap {
  static constexpr int kRocks = K;
  int size = 0;  // n: the grid is n x n
  Cell start{};
  std::array<Cell, K> rocks{};
};

// RockSample(7, 8): 7 x 7, 8 rocks, start (0, 3).
inline constexpr RockMap<8> kMap78{7, {0, 3}, {{{2, 0}, {0, 1}, {3, 1}, {6, 3}, {2, 4}, {3, 4}, {5, 5}, {1, 6}}}};

// RockSample(11, 11): 11 x 11, 11 rocks, start (0, 5).
inline constexpr RockMap<11> kMap1111{
    11, {0, 5}, {{{0, 3}, {0, 7}, {1, 8}, {2, 4}, {3, 3}, {3, 8}, {4, 3}, {5, 8}, {6, 1}, {9, 3}, {9, 9}}}};

}  // namespace sextant::rocksample
