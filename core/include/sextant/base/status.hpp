#pragma once
// Errors in core/ are values, never exceptions (docs/architecture.md,
// "Rules of the house").
#include <cstdint>

namespace sextant {

enum class Status : std::uint8_t {
  ok = 0,
  invalid_argument,   // a parameter outside its accepted range
  capacity_exceeded,  // a fixed-capacity container or pool is full
  deadline_reached,   // the planning deadline expired first
  budget_exhausted,   // iteration budget used up before certification
  numerical_failure,  // e.g. every particle weight vanished
};

constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::invalid_argument: return "invalid argument";
    case Status::capacity_exceeded: return "capacity exceeded";
    case Status::deadline_reached: return "deadline reached";
    case Status::budget_exhausted: return "budget exhausted";
    case Status::numerical_failure: return "numerical failure";
  }
  return "unknown";
}

// A value together with the status of the computation that produced it. The
// value is always initialised, so reading it after a failure is defined (it
// holds the best answer available, e.g. the best action so far).
template <typename T>
struct Result {
  T value{};
  Status status = Status::ok;
  [[nodiscard]] constexpr bool ok() const { return status == Status::ok; }
};

}  // namespace sextant
