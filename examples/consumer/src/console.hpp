#pragma once
// The example's output: whole lines built in a fixed buffer and handed to
// console_write, which each target implements (console_host.cpp: stdout;
// console_semihost.cpp: the semihosting console of the Cortex-M7 image).
// Numbers are formatted here rather than by printf, whose floating-point
// path allocates in newlib, so that both targets print the same text.
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace consumer {

// Writes a NUL-terminated string to the target's console.
void console_write(const char* text);

class Line {
 public:
  Line& text(const char* s) {
    while (*s != '\0') put(*s++);
    return *this;
  }
  Line& integer(long long n) {
    if (n < 0) {
      put('-');
      return digits(static_cast<unsigned long long>(-(n + 1)) + 1u);
    }
    return digits(static_cast<unsigned long long>(n));
  }
  // Fixed point with three decimals, rounded half away from zero.
  Line& fixed(double v) {
    if (std::isnan(v)) return text("nan");
    if (v > 1e15) return text("inf");
    if (v < -1e15) return text("-inf");
    const double scaled = v * 1000.0;
    long long n = static_cast<long long>(scaled < 0.0 ? scaled - 0.5 : scaled + 0.5);
    if (n < 0) {
      put('-');
      n = -n;
    }
    digits(static_cast<unsigned long long>(n / 1000));
    put('.');
    const int frac = static_cast<int>(n % 1000);
    put(static_cast<char>('0' + frac / 100));
    put(static_cast<char>('0' + frac / 10 % 10));
    put(static_cast<char>('0' + frac % 10));
    return *this;
  }
  Line& yes_no(bool b) { return text(b ? "yes" : "no"); }
  // Ends the line and writes it.
  void end() {
    put('\n');
    buffer_[length_] = '\0';
    console_write(buffer_);
    length_ = 0;
  }

 private:
  void put(char c) {
    if (length_ + 2 < sizeof(buffer_)) buffer_[length_++] = c;
  }
  Line& digits(unsigned long long n) {
    char d[24];
    int i = 0;
    do {
      d[i++] = static_cast<char>('0' + n % 10);
      n /= 10;
    } while (n != 0);
    while (i > 0) put(d[--i]);
    return *this;
  }
  char buffer_[256] = {};
  std::size_t length_ = 0;
};

}  // namespace consumer
