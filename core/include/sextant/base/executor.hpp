#pragma once
// core/ owns no threads. A planner that can split its work hands an Executor
// a batch of independent tasks; the board decides who runs them: the serial
// executor here (the MCU boards, and every call path that names none), or a
// pool of worker threads created before planning (firmware/threads, Linux
// only).
//
// Determinism does not depend on the executor: each task writes its result
// into a slot of its own, preallocated by the planner, and the planner reduces
// the slots in task order once the batch is done. Which worker ran which task,
// and when, changes no number (docs/algorithm.md section 6: every draw is keyed
// by its node, not by the order of evaluation).
#include <cstddef>

namespace sextant {

// The most workers any executor has (the Linux pool's limit), so that a
// workspace sized for it fits every executor.
inline constexpr std::size_t kMaxExecutorWorkers = 64;

// The work of one batch: run(t, w) does task t on worker w (w < workers() of
// the executor running it, so that the task uses worker w's workspace).
class TaskBatch {
 public:
  virtual void run(std::size_t task, std::size_t worker) = 0;

 protected:
  ~TaskBatch() = default;
};

class Executor {
 public:
  // How many workers may run tasks at once (each needs its own workspace).
  [[nodiscard]] virtual std::size_t workers() const = 0;
  // Runs tasks 0 .. count - 1 of `batch`, each exactly once, and returns when
  // all are done. Never allocates.
  virtual void run(TaskBatch& batch, std::size_t count) = 0;

 protected:
  ~Executor() = default;
};

// Every task on the calling thread, in task order, as worker 0.
class SerialExecutor final : public Executor {
 public:
  [[nodiscard]] std::size_t workers() const override { return 1; }
  void run(TaskBatch& batch, std::size_t count) override {
    for (std::size_t t = 0; t < count; ++t) batch.run(t, 0);
  }
};

}  // namespace sextant
