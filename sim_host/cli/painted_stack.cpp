#include "painted_stack.hpp"

#include <pthread.h>
#include <sys/mman.h>

#include <cstring>
#include <ctime>
#include <exception>
#include <stdexcept>
#include <string>

namespace sextant::cli {
namespace {

constexpr unsigned char kPaint = 0xA5;

struct Job {
  const std::function<void()>* body = nullptr;
  std::exception_ptr error;
};

void* thread_main(void* arg) {
  Job& job = *static_cast<Job*>(arg);
  try {
    (*job.body)();
  } catch (...) {
    job.error = std::current_exception();
  }
  return nullptr;
}

}  // namespace

PaintedStackThread::PaintedStackThread(std::size_t bytes) : bytes_(bytes) {
  void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::runtime_error("cannot map a stack of " + std::to_string(bytes_) + " bytes");
  base_ = static_cast<unsigned char*>(p);
  std::memset(base_, kPaint, bytes_);
}

PaintedStackThread::~PaintedStackThread() { munmap(base_, bytes_); }

void PaintedStackThread::run(const std::function<void()>& body, const std::function<void()>& while_waiting,
                             int poll_ms) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  if (pthread_attr_setstack(&attr, base_, bytes_) != 0) {
    pthread_attr_destroy(&attr);
    throw std::runtime_error("pthread_attr_setstack refused a stack of " + std::to_string(bytes_) + " bytes");
  }
  Job job{&body, nullptr};
  pthread_t thread;
  const int rc = pthread_create(&thread, &attr, thread_main, &job);
  pthread_attr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start the soak thread: " + std::string(std::strerror(rc)));
  for (;;) {
    timespec until{};
    clock_gettime(CLOCK_REALTIME, &until);
    until.tv_nsec += static_cast<long>(poll_ms) * 1'000'000L;
    until.tv_sec += until.tv_nsec / 1'000'000'000L;
    until.tv_nsec %= 1'000'000'000L;
    if (pthread_timedjoin_np(thread, nullptr, &until) == 0) break;
    if (while_waiting) while_waiting();
  }
  if (while_waiting) while_waiting();
  if (job.error) std::rethrow_exception(job.error);
}

// Reads bytes below the live stack: not an error here, and AddressSanitizer
// must not see it as one.
__attribute__((no_sanitize("address"))) std::size_t PaintedStackThread::high_water() const {
  std::size_t untouched = 0;
  while (untouched < bytes_ && base_[untouched] == kPaint) ++untouched;
  return bytes_ - untouched;
}

}  // namespace sextant::cli
