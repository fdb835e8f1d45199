#include "planning/planner_threads.hpp"

#include <stdexcept>
#include <string>
#include <thread>

namespace sextant::planning {

std::size_t default_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  if (n == 0) return 1;
  return n < threads::ThreadPool::kMaxWorkers ? n : threads::ThreadPool::kMaxWorkers;
}

PlannerThreads::PlannerThreads(std::size_t threads) : threads_(threads) {
  if (threads <= 1) {
    threads_ = 1;
    return;
  }
  pool_.emplace();
  if (pool_->start(threads) != Status::ok) {
    pool_.reset();
    throw std::runtime_error("--threads " + std::to_string(threads) + ": the system refused to start the threads");
  }
}

}  // namespace sextant::planning
