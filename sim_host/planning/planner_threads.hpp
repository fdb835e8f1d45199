#pragma once
// `--threads N` on the host: one pool of worker threads per command (made
// before any planning, firmware/threads), and for each planner a parallel
// workspace with one engine per worker (core/include/sextant/sparse/workers.hpp).
// One thread means the serial planners, exactly the code path without threads.
// The results are the same for every N; only the time changes.
#include <cstddef>
#include <memory>
#include <optional>

#include "sextant/sparse/workers.hpp"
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

// A planner's parallel workspace on a command's pool, allocated here, before
// planning: get() is what its plan() takes (null with one thread, or for a
// planner that runs serially).
template <class Planner>
class PlannerWorkers {
  using Inline = sparse::InlineWorkers<Planner, kMaxExecutorWorkers>;

 public:
  explicit PlannerWorkers(PlannerThreads& threads) {
    if constexpr (sparse::WorkersOf<Planner>::kHas) {
      Executor* executor = threads.executor();
      if (executor == nullptr) return;
      workers_ = std::make_unique<Inline>();
      if (!workers_->attach(*executor)) workers_.reset();
    }
  }
  typename Inline::Workers* get() { return workers_ ? &workers_->workers : nullptr; }

 private:
  std::unique_ptr<Inline> workers_;
};

}  // namespace sextant::planning
