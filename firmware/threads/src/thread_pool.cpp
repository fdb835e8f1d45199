#include "sextant/threads/thread_pool.hpp"

namespace sextant::threads {
namespace {

// Spins before sleeping: a batch follows the last within microseconds while a
// session runs, far less than a futex wake-up costs; between sessions the
// threads sleep.
constexpr int kSpins = 20000;
// ThreadPool::entry_: the batch is open (workers may still join it) while this bit is set.
constexpr std::uint32_t kOpen = 0x80000000u;

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield" ::: "memory");
#endif
}

}  // namespace

Status ThreadPool::start(std::size_t workers) {
  if (started_ || workers < 1 || workers > kMaxWorkers) return Status::invalid_argument;
  for (std::size_t w = 1; w < workers; ++w) {
    starts_[w] = {this, w};
    if (pthread_create(&threads_[w], nullptr, &ThreadPool::thread_main, &starts_[w]) != 0) {
      stop_threads(w);
      return Status::capacity_exceeded;
    }
  }
  workers_ = workers;
  started_ = true;
  return Status::ok;
}

ThreadPool::~ThreadPool() {
  if (started_) stop_threads(workers_);
}

void ThreadPool::stop_threads(std::size_t created) {
  stopping_.store(true, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  generation_.notify_all();
  for (std::size_t w = 1; w < created; ++w) pthread_join(threads_[w], nullptr);
}

void* ThreadPool::thread_main(void* self_and_index) {
  const Start* s = static_cast<const Start*>(self_and_index);
  s->pool->worker_loop(s->worker);
  return nullptr;
}

void ThreadPool::take_tasks(std::size_t worker) {
  for (;;) {
    const std::size_t t = next_task_.fetch_add(1, std::memory_order_relaxed);
    if (t >= count_) return;
    batch_->run(t, worker);
  }
}

void ThreadPool::worker_loop(std::size_t worker) {
  std::uint32_t seen = 0;
  for (;;) {
    std::uint32_t now = generation_.load(std::memory_order_acquire);
    for (int i = 0; i < kSpins && now == seen; ++i) {
      cpu_relax();
      now = generation_.load(std::memory_order_acquire);
    }
    while (now == seen) {
      generation_.wait(seen, std::memory_order_acquire);
      now = generation_.load(std::memory_order_acquire);
    }
    seen = now;
    if (stopping_.load(std::memory_order_acquire)) return;
    // Join the batch only while it is open: a worker that wakes after the
    // caller has taken every task skips it, so the caller never waits for a
    // thread the system has not scheduled yet.
    std::uint32_t v = entry_.load(std::memory_order_acquire);
    bool joined = false;
    while ((v & kOpen) != 0 && !joined) {
      joined = entry_.compare_exchange_weak(v, v + 1, std::memory_order_acq_rel, std::memory_order_acquire);
    }
    if (!joined) continue;
    take_tasks(worker);
    // The last to leave a closed batch wakes the caller (1: closed, one inside).
    if (entry_.fetch_sub(1, std::memory_order_acq_rel) == 1) entry_.notify_one();
  }
}

void ThreadPool::run(TaskBatch& batch, std::size_t count) {
  if (workers_ == 1 || count <= 1) {
    for (std::size_t t = 0; t < count; ++t) batch.run(t, 0);
    return;
  }
  batch_ = &batch;
  count_ = count;
  next_task_.store(0, std::memory_order_relaxed);
  entry_.store(kOpen, std::memory_order_release);       // publishes the batch to joiners
  generation_.fetch_add(1, std::memory_order_acq_rel);  // wakes the workers
  generation_.notify_all();
  take_tasks(0);
  // Close the batch, then wait for the workers that joined it to finish their tasks.
  std::uint32_t inside = entry_.fetch_and(~kOpen, std::memory_order_acq_rel) & ~kOpen;
  for (int i = 0; i < kSpins && inside != 0; ++i) {
    cpu_relax();
    inside = entry_.load(std::memory_order_acquire);
  }
  while (inside != 0) {
    entry_.wait(inside, std::memory_order_acquire);
    inside = entry_.load(std::memory_order_acquire);
  }
}

}  // namespace sextant::threads
