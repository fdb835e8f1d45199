// Laser Tag's reading table and constructor, compiled under the embedded
// flags (no exceptions, no RTTI) on every target; the concepts are checked
// here.
#include "sextant/laser_tag/laser_tag_model.hpp"

#include "sextant/base/portable_math.hpp"
#include "sextant/model/knowledge.hpp"

namespace sextant::laser_tag {

// A beam of range R reads r with probability P(r <= R - |e| < r + 1), the
// bottom bucket r = 0 taking everything below 1: with Phi the standard
// normal distribution function and s = 2.5,
//     P(r) = 2 [Phi(min(r + 1 - R, 0) / s) - Phi((r - R) / s)],  r >= 1,
//     P(0) = 2 Phi(min(1 - R, 0) / s),
// for r < ceil(R): the buckets sum to 2 Phi(0) = 1.
ReadingTable make_reading_table() {
  ReadingTable t;
  for (int diagonal = 0; diagonal < 2; ++diagonal) {
    for (int d = 1; d <= kMaxBeamCells; ++d) {
      const double range = diagonal != 0 ? static_cast<double>(d) * LaserTagModel::kSqrt2 : static_cast<double>(d);
      int buckets = 0;
      while (static_cast<double>(buckets) < range && buckets < kMaxReadings) ++buckets;
      t.buckets[static_cast<std::size_t>(diagonal)][static_cast<std::size_t>(d)] = buckets;
      for (int r = 0; r < buckets; ++r) {
        const double top = static_cast<double>(r + 1) - range;
        const double upper = portable::normal_cdf_nonpositive((top < 0.0 ? top : 0.0) / kLaserSigma);
        const double lower =
            r == 0 ? 0.0 : portable::normal_cdf_nonpositive((static_cast<double>(r) - range) / kLaserSigma);
        t.log_p[static_cast<std::size_t>(diagonal)][static_cast<std::size_t>(d)][static_cast<std::size_t>(r)] =
            portable::log_positive(2.0 * (upper - lower));
      }
    }
  }
  return t;
}

LaserTagModel::LaserTagModel() : table_(make_reading_table()) {
  double g = 1.0;
  for (double& p : gamma_pow_) {
    p = g;
    g *= kDiscount;
  }
}

static_assert(model::GenerativeModel<LaserTagModel>);
static_assert(model::GenerativeModel<LaserTagWithKnownValue>);
static_assert(model::HasTerminalValue<LaserTagWithKnownValue>);
static_assert(LaserTagModel::free_cell(kFreeCells - 1).x == kColumns - 1);
static_assert(model::HasTerminalValueRange<LaserTagWithKnownValue>);

}  // namespace sextant::laser_tag

// The firmware profile too: the images compile it under the same flags.
#include "sextant/laser_tag/firmware_profiles.hpp"
