#include "sextant/beacon/reading.hpp"

#include "sextant/link/wire.hpp"

namespace sextant::beacon {

std::size_t encode_reading(const BeaconReading& r, std::span<std::uint8_t> out) {
  link::ByteWriter w(out);
  w.u32(r.beacon);
  w.f64(r.measurement[0]);
  w.f64(r.measurement[1]);
  return w.ok() ? w.size() : 0;
}

bool decode_reading(std::span<const std::uint8_t> in, BeaconReading& out) {
  link::ByteReader r(in);
  BeaconReading v;
  v.beacon = r.u32();
  v.measurement[0] = r.f64();
  v.measurement[1] = r.f64();
  if (!r.finished()) return false;
  out = v;
  return true;
}

}  // namespace sextant::beacon
