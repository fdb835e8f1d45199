#pragma once
// The Linux boards' executor (core/include/sextant/base/executor.hpp): a fixed
// pool of worker threads, created by start() before planning and joined by the
// destructor. The calling thread is worker 0 and takes tasks too, so a pool of
// n workers runs n - 1 threads. Tasks are handed out one at a time from a
// shared counter, which balances subtrees of unequal size; which worker ran a
// task changes no result (each task writes its own slot).
//
// run() allocates nothing and makes no system call while work is flowing: an
// idle worker spins on the batch counter for a while, then sleeps on it
// (std::atomic wait, a futex on Linux), so the start of a batch costs a wake-up
// only after a pause in planning. A worker joins a batch only while tasks are
// left to take; the caller waits for those that joined, never for a thread
// that was not running (on a loaded machine it does the batch alone). Linux (host and aarch64) only: the MCU boards
// run the serial executor.
#include <pthread.h>

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "sextant/base/executor.hpp"
#include "sextant/base/status.hpp"

namespace sextant::threads {

class ThreadPool final : public Executor {
 public:
  static constexpr std::size_t kMaxWorkers = kMaxExecutorWorkers;

  ThreadPool() = default;
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Creates workers - 1 threads (1 <= workers <= kMaxWorkers; once).
  // invalid_argument for a count out of range or a second start,
  // capacity_exceeded when the system refuses a thread (none is left running).
  [[nodiscard]] Status start(std::size_t workers);

  [[nodiscard]] std::size_t workers() const override { return workers_; }
  void run(TaskBatch& batch, std::size_t count) override;

 private:
  static void* thread_main(void* self_and_index);
  void worker_loop(std::size_t worker);
  void take_tasks(std::size_t worker);
  void stop_threads(std::size_t created);

  struct Start {
    ThreadPool* pool = nullptr;
    std::size_t worker = 0;
  };

  pthread_t threads_[kMaxWorkers] = {};
  Start starts_[kMaxWorkers] = {};
  std::size_t workers_ = 1;
  bool started_ = false;
  TaskBatch* batch_ = nullptr;
  std::size_t count_ = 0;
  // Bumped once per batch (and once to stop); workers wait for it to move.
  alignas(64) std::atomic<std::uint32_t> generation_{0};
  alignas(64) std::atomic<std::size_t> next_task_{0};
  // The workers inside the current batch, plus a bit while it is open to
  // them; run() closes it and returns when none is left inside.
  alignas(64) std::atomic<std::uint32_t> entry_{0};
  std::atomic<bool> stopping_{false};
};

}  // namespace sextant::threads
