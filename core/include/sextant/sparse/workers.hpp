#pragma once
// The sparse planners' side of an Executor (base/executor.hpp): the children of
// one posterior are independent subtrees (every draw is keyed by the node), so
// a planner hands them out as tasks. Each worker has a workspace of its own, an
// engine preallocated by the caller; on its first task of a batch it forks the
// planner's engine at the posterior's depth (SparseEngine::fork), and after the
// batch its counters are joined back. Each task writes its result into a slot
// the planner owns, and the planner sums the slots in child order, the order of
// the serial loop, so the numbers are the same for any number of workers.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "sextant/base/deadline.hpp"
#include "sextant/base/executor.hpp"
#include "sextant/base/panic.hpp"

namespace sextant::sparse {

// One worker's workspace (allocated by the caller, before planning).
template <class Engine>
struct WorkerSlot {
  Engine engine;
  std::uint64_t batch = 0;  // the last batch whose fork this engine holds
  int action = -1;          // the action the forked posterior is propagated by (-1: none yet)
};

// A planner's parallel workspace: the executor, the workers' engines and one
// result slot per task of a batch (Value: what a task computes). The caller
// allocates it before planning and passes it to plan(); a planner without one
// runs its serial loops.
template <class Engine, class Value, std::size_t MaxTasks>
class SparseWorkers {
 public:
  using Slot = WorkerSlot<Engine>;
  static constexpr std::size_t kTasks = MaxTasks;

  // Runs later batches on `executor`, worker w in slots[w]. False (and
  // serial) when there are fewer slots than workers.
  bool attach(Executor& executor, std::span<Slot> slots) {
    if (slots.size() < executor.workers()) {
      detach();
      return false;
    }
    executor_ = &executor;
    slots_ = slots;
    return true;
  }
  void detach() {
    executor_ = nullptr;
    slots_ = {};
  }
  // True when batches go to an executor; false: the planner's serial loops.
  [[nodiscard]] bool attached() const { return executor_ != nullptr; }

  // The result slot of task t of the current batch.
  Value& value(std::size_t t) { return values_[t]; }

  // Runs task(slot, t) for t < count <= MaxTasks, where slot.engine is a fork of `main`
  // at depth k; then joins every forked engine back into `main`.
  template <class Task>
  void run(Engine& main, int k, std::size_t count, Task& task) {
    SEXTANT_CHECK(count <= MaxTasks);
    ++batch_;
    Batch<Task> b{*this, main, k, task};
    executor_->run(b, count);
    for (Slot& s : slots_) {
      if (s.batch == batch_) main.join(s.engine);
    }
  }

 private:
  template <class Task>
  struct Batch final : TaskBatch {
    Batch(SparseWorkers& w, const Engine& m, int depth, Task& t) : workers(w), main(m), k(depth), task(t) {}
    void run(std::size_t t, std::size_t worker) override {
      Slot& s = workers.slots_[worker];
      if (s.batch != workers.batch_) {
        s.engine.fork(main, k);
        s.batch = workers.batch_;
        s.action = -1;
      }
      task(s, t);
    }
    SparseWorkers& workers;
    const Engine& main;
    int k;
    Task& task;
  };

  Executor* executor_ = nullptr;
  std::span<Slot> slots_{};
  std::uint64_t batch_ = 0;
  std::array<Value, MaxTasks> values_{};
};

// A planner's parallel workspace type, for code that takes any planner (the
// mission loop, the command line): kHas is false for a planner without one
// (it runs serially), and `type` is then a stand-in that is never attached.
struct SerialOnlyWorkers {
  using Slot = int;
  bool attach(Executor& /*executor*/, std::span<Slot> /*slots*/) { return false; }
};
template <class Planner>
struct WorkersOf {
  static constexpr bool kHas = false;
  using type = SerialOnlyWorkers;
};
template <class Planner>
requires requires { typename Planner::Workers; }
struct WorkersOf<Planner> {
  static constexpr bool kHas = true;
  using type = typename Planner::Workers;
};

// A planner's parallel workspace with its workers' slots inline (a board's
// static storage, or one allocation on the host), for an executor of at most
// MaxWorkers workers.
template <class Planner, std::size_t MaxWorkers>
struct InlineWorkers {
  using Workers = typename WorkersOf<Planner>::type;
  Workers workers{};
  std::array<typename Workers::Slot, MaxWorkers> slots{};

  // Runs the planner's batches on `executor`; false (and serial) when the
  // planner has no parallel workspace or the executor has too many workers.
  bool attach(Executor& executor) {
    if (executor.workers() > MaxWorkers) return false;
    return workers.attach(executor, std::span<typename Workers::Slot>(slots.data(), executor.workers()));
  }
};

// Calls planner.plan(...) with `workers` wherever the planner's signature
// takes them (after the iteration observer for the planners that have one);
// null or a planner without a parallel workspace: the serial plan().
template <class Planner, class Model, class Belief, class Params>
decltype(auto) plan_with_workers(Planner& planner, const Model& model, const Belief& root, const Params& params,
                                 const Deadline& deadline, typename WorkersOf<Planner>::type* workers) {
  if constexpr (!WorkersOf<Planner>::kHas) {
    (void)workers;
    return planner.plan(model, root, params, deadline);
  } else if constexpr (requires { planner.plan(model, root, params, deadline, workers); }) {
    return planner.plan(model, root, params, deadline, workers);
  } else {
    return planner.plan(model, root, params, deadline, nullptr, workers);
  }
}

}  // namespace sextant::sparse
