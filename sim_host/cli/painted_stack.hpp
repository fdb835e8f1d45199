#pragma once
// A thread whose stack is a buffer of ours, painted with a known byte before
// it starts, so that the deepest point the stack ever reached can be read off
// afterwards (the stack high-water mark, as an MCU's stack painting gives it).
// The soak benchmark runs its missions on one, and checks that the mark does
// not grow from mission to mission.
#include <cstddef>
#include <functional>

namespace sextant::cli {

class PaintedStackThread {
 public:
  explicit PaintedStackThread(std::size_t bytes);
  ~PaintedStackThread();
  PaintedStackThread(const PaintedStackThread&) = delete;
  PaintedStackThread& operator=(const PaintedStackThread&) = delete;

  // Runs `body` on the painted stack and waits for it to return, calling
  // `while_waiting` (may be empty) on the calling thread about every
  // `poll_ms` milliseconds meanwhile: progress reports belong there, so that
  // their stack (printf's is deep) does not count as the body's. Throws
  // std::runtime_error when the thread cannot be created; an exception
  // thrown by `body` is rethrown here.
  void run(const std::function<void()>& body, const std::function<void()>& while_waiting = {}, int poll_ms = 200);

  // Bytes between the stack's top and the deepest byte written so far: the
  // high-water mark since the buffer was painted. May be called from the
  // body (the stack only grows down past what it has used).
  [[nodiscard]] std::size_t high_water() const;
  [[nodiscard]] std::size_t size() const { return bytes_; }

 private:
  std::size_t bytes_;
  unsigned char* base_ = nullptr;
};

}  // namespace sextant::cli
