#pragma once
// `--threads N` on the host: one pool of worker threads per command (made
// before any planning, firmware/threads), and for each planner a parallel
// workspace with one engine per worker (core/include/sextant/sparse/workers.hpp).
// One thread means the serial planners, exactly the code path without threads.
// The results are the same for every N; only the time changes.
#include <cstddef>
#include <memory>
#include <optional>

#include "sextant/threads/thread_pool.hpp"

namespace sextant::planning {

// All cores of this machine (at least 1): the default of --threads.
std::size_t default_threads();

// The pool of a command; threads() == 1: none (serial).
class PlannerThreads {
 public:
  // 1 <= threads <= threads::ThreadPool::kMaxWorkers (the command line checks
  // the range); throws std::runtime_error when the system refuses a thread.
  explicit PlannerThreads(std::size_t threads);
  [[nodiscard]] std::size_t threads() const { return threads_; }
  // The executor, or null for one thread.
  Executor* executor() { return pool_ ? &*pool_ : nullptr; }

 private:
  std::size_t threads_ = 1;
  std::optional<threads::ThreadPool> pool_;
};

// The parallel workspace type of a planner (a planner without one runs serially).
template <class Planner>
struct WorkersOf {
  static constexpr bool kHas = false;
  struct type {
    using Slot = int;
  };
};
template <class Planner>
requires requires { typename Planner::Workers; }
struct WorkersOf<Planner> {
  static constexpr bool kHas = true;
  using type = typename Planner::Workers;
};

// A planner's parallel workspace on a command's pool, allocated here, before
// planning: get() is what its plan() takes (null with one thread).
template <class Planner>
class PlannerWorkers {
  using Workers = typename WorkersOf<Planner>::type;

 public:
  explicit PlannerWorkers(PlannerThreads& threads) {
    Executor* executor = threads.executor();
    if constexpr (WorkersOf<Planner>::kHas) {
      if (executor == nullptr) return;
      const std::size_t n = executor->workers();
      slots_ = std::make_unique<typename Workers::Slot[]>(n);
      workers_ = std::make_unique<Workers>();
      (void)workers_->attach(*executor, {slots_.get(), n});
    }
  }
  Workers* get() { return workers_.get(); }

 private:
  std::unique_ptr<Workers> workers_;
  std::unique_ptr<typename Workers::Slot[]> slots_;
};

}  // namespace sextant::planning
