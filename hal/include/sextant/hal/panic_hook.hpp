#pragma once
// The panic hook: every board supplies a handler for impossible states (it
// reports the message and halts; it must not return) and installs it with
// sextant::set_panic_handler. PanicHandlerScope installs one for a scope and
// restores the previous handler afterwards (tests, nested boards).
#include "sextant/base/panic.hpp"

namespace sextant::hal {

class PanicHandlerScope {
 public:
  explicit PanicHandlerScope(PanicHandler handler) : previous_(set_panic_handler(handler)) {}
  ~PanicHandlerScope() { set_panic_handler(previous_); }
  PanicHandlerScope(const PanicHandlerScope&) = delete;
  PanicHandlerScope& operator=(const PanicHandlerScope&) = delete;

 private:
  PanicHandler previous_;
};

}  // namespace sextant::hal
