// Reset and fault handling of the MPS2 AN500 (Cortex-M7) under qemu.
// Reset: enable the FPU, copy .data, zero .bss, start the console
// (semihosting stdio in test binaries), run the static constructors, exit(main(argc, argv)) with the
// arguments from semihosting's command line (qemu's -append; see
// toolchain/qemu-mps2-an500.sh).
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "semihost.hpp"

extern "C" {
// Linker script symbols.
extern std::uint32_t __stack_top;
extern std::uint8_t __data_load;
extern std::uint8_t __data_start;
extern std::uint8_t __data_end;
extern std::uint8_t __bss_start;
extern std::uint8_t __bss_end;

void __libc_init_array();
// The runtime chooses the console: test binaries start newlib's semihosting
// stdio (test_heap.cpp); the firmware image has none (no_heap.cpp), because
// newlib's stdio allocates its FILE buffers.
void sextant_console_init();
int main(int argc, char** argv);

void Reset_Handler();
void sextant_fault_handler();
}

namespace {

volatile std::uint32_t& reg(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }

constexpr std::uintptr_t kCpacr = 0xE000ED88u;  // Coprocessor Access Control Register

// Grants full access to CP10 and CP11 (the FPU). Must run before the first
// floating-point instruction; the barriers make the change take effect.
void enable_fpu() {
  reg(kCpacr) = reg(kCpacr) | (0xFu << 20);
  __asm volatile("dsb\n\tisb" ::: "memory");
}

constexpr int kMaxArgs = 16;
char g_cmdline[512];
char* g_argv[kMaxArgs + 1];

// Splits the command line qemu hands over (program name first, words
// separated by spaces) into argv. Empty on failure: argc 0 is still valid.
int read_arguments() {
  struct {
    char* buffer;
    int length;
  } block{g_cmdline, static_cast<int>(sizeof(g_cmdline))};
  if (sextant::board::semihost(sextant::board::kSysGetCmdline, &block) != 0) return 0;
  int argc = 0;
  char* p = g_cmdline;
  while (*p != '\0' && argc < kMaxArgs) {
    while (*p == ' ') *p++ = '\0';
    if (*p == '\0') break;
    g_argv[argc++] = p;
    while (*p != '\0' && *p != ' ') ++p;
  }
  g_argv[argc] = nullptr;
  return argc;
}

}  // namespace

extern "C" void Reset_Handler() {
  enable_fpu();
  std::memcpy(&__data_start, &__data_load, static_cast<std::size_t>(&__data_end - &__data_start));
  std::memset(&__bss_start, 0, static_cast<std::size_t>(&__bss_end - &__bss_start));
  sextant_console_init();
  __libc_init_array();
  const int argc = read_arguments();
  std::exit(main(argc, g_argv));
}

// Any fault ends the program with a failing exit code instead of a silent hang.
// (70: EX_SOFTWARE; qemu passes it on through semihosting SYS_EXIT.)
extern "C" void sextant_fault_handler() { std::_Exit(70); }

using Vector = void (*)();

// The Cortex-M vector table: initial stack pointer, then the handlers.
extern "C" __attribute__((section(".isr_vector"), used)) const Vector sextant_vector_table[16] = {
    reinterpret_cast<Vector>(&__stack_top),
    Reset_Handler,
    sextant_fault_handler,  // NMI
    sextant_fault_handler,  // HardFault
    sextant_fault_handler,  // MemManage
    sextant_fault_handler,  // BusFault
    sextant_fault_handler,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    sextant_fault_handler,  // SVCall
    sextant_fault_handler,  // DebugMonitor
    nullptr,
    sextant_fault_handler,  // PendSV
    sextant_fault_handler,  // SysTick
};
