// The fixed-capacity containers, the status type and the panic hook.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string_view>

#include "alloc_guard.hpp"
#include "sextant/base/fixed_vector.hpp"
#include "sextant/base/panic.hpp"
#include "sextant/base/pool.hpp"
#include "sextant/base/status.hpp"

using sextant::FixedVector;
using sextant::Handle;
using sextant::Pool;

TEST_CASE("pool hands out distinct slots until full, then reports exhaustion") {
  static Pool<int, 4> pool;
  pool.clear();
  sextant::test::AllocationGuard guard;
  Handle h[4];
  for (int i = 0; i < 4; ++i) {
    h[i] = pool.allocate();
    REQUIRE(h[i].valid());
    pool[h[i]] = i * 10;
  }
  CHECK(pool.size() == 4);
  CHECK_FALSE(pool.exhausted());
  const Handle none = pool.allocate();
  CHECK_FALSE(none.valid());
  CHECK(pool.exhausted());
  for (int i = 0; i < 4; ++i) CHECK(pool[h[i]] == i * 10);
  CHECK(guard.allocations() == 0);
}

TEST_CASE("pool reuses released slots and value-initialises them") {
  Pool<int, 3> pool;
  const Handle a = pool.allocate();
  const Handle b = pool.allocate();
  pool[a] = 5;
  pool[b] = 6;
  pool.release(a);
  CHECK_FALSE(pool.owns(a));
  CHECK(pool.size() == 1);
  const Handle c = pool.allocate();
  CHECK(c == a);  // the free list gives the released slot back
  CHECK(pool[c] == 0);
  CHECK(pool[b] == 6);
  CHECK(pool.high_water() == 2);
  pool.clear();
  CHECK(pool.size() == 0);
  CHECK_FALSE(pool.owns(b));
}

TEST_CASE("fixed vector refuses to grow past its capacity") {
  FixedVector<double, 3> v;
  CHECK(v.empty());
  CHECK(v.push_back(1.0));
  CHECK(v.push_back(2.0));
  CHECK(v.push_back(3.0));
  CHECK(v.full());
  CHECK_FALSE(v.push_back(4.0));
  CHECK(v.size() == 3);
  double sum = 0.0;
  for (double x : v) sum += x;
  CHECK(sum == doctest::Approx(6.0));
  CHECK_FALSE(v.resize(4));
  CHECK(v.resize(1));
  CHECK(v.back() == doctest::Approx(1.0));
  v.pop_back();
  CHECK(v.empty());
}

TEST_CASE("result carries a value and a status") {
  sextant::Result<int> r{7, sextant::Status::budget_exhausted};
  CHECK_FALSE(r.ok());
  CHECK(r.value == 7);
  CHECK(std::string_view(sextant::to_string(r.status)) == "budget exhausted");
  CHECK(sextant::Result<int>{}.ok());
}

namespace {
const char* g_last_panic = nullptr;
[[noreturn]] void abort_after_recording(const char* message, const char*, int);
}  // namespace

TEST_CASE("the panic hook is replaceable and returns the previous handler") {
  const auto previous = sextant::set_panic_handler(&abort_after_recording);
  CHECK((previous == nullptr));
  const bool got_ours_back = sextant::set_panic_handler(previous) == &abort_after_recording;
  CHECK(got_ours_back);
  CHECK(g_last_panic == nullptr);
}

namespace {
void abort_after_recording(const char* message, const char*, int) {
  g_last_panic = message;
  std::abort();
}
}  // namespace
