// The beacon reading's link codec: every field, NaN and infinities bit for
// bit (the gate, not the link, decides about them), and exact sizes only.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "sextant/beacon/reading.hpp"

using namespace sextant;

TEST_CASE("a beacon reading crosses the codec bit for bit, NaN and infinities included") {
  beacon::BeaconReading r;
  r.beacon = 2;
  r.measurement = {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()};
  std::array<std::uint8_t, 64> buf{};
  const std::size_t n = beacon::encode_reading(r, buf);
  REQUIRE(n == beacon::kReadingBytes);
  beacon::BeaconReading out;
  REQUIRE(beacon::decode_reading(std::span<const std::uint8_t>(buf.data(), n), out));
  CHECK(out.beacon == 2);
  CHECK(std::isnan(out.measurement[0]));
  CHECK(std::isinf(out.measurement[1]));
  CHECK(out.measurement[1] < 0.0);

  r.measurement = {0.1, -1.0e-300};
  REQUIRE(beacon::encode_reading(r, buf) == n);
  REQUIRE(beacon::decode_reading(std::span<const std::uint8_t>(buf.data(), n), out));
  for (int i = 0; i < 2; ++i) {
    std::uint64_t a = 0, b = 0;
    std::memcpy(&a, &r.measurement[static_cast<std::size_t>(i)], 8);
    std::memcpy(&b, &out.measurement[static_cast<std::size_t>(i)], 8);
    CHECK(a == b);
  }
}

TEST_CASE("the codec refuses a short buffer and bytes of the wrong length") {
  beacon::BeaconReading r;
  std::array<std::uint8_t, beacon::kReadingBytes - 1> small{};
  CHECK(beacon::encode_reading(r, small) == 0);
  std::array<std::uint8_t, beacon::kReadingBytes + 1> bytes{};
  beacon::BeaconReading out;
  out.beacon = 77;
  CHECK_FALSE(beacon::decode_reading(std::span<const std::uint8_t>(bytes.data(), beacon::kReadingBytes - 1), out));
  CHECK_FALSE(beacon::decode_reading(std::span<const std::uint8_t>(bytes.data(), beacon::kReadingBytes + 1), out));
  CHECK(out.beacon == 77);  // untouched
  CHECK(beacon::decode_reading(std::span<const std::uint8_t>(bytes.data(), beacon::kReadingBytes), out));
}
