# Cross build for the MCU: a bare-metal Cortex-M7 (double-precision FPv5,
# hard float) with arm-none-eabi-gcc and newlib. Executables are linked with
# the start-up code and linker script of the qemu mps2-an500 board
# (firmware/boards/mps2_an500/) and run under qemu-system-arm with
# semihosting; ctest goes through toolchain/qemu-mps2-an500.sh, which returns
# the program's exit code.
#   cmake --preset cortex-m7 && cmake --build --preset cortex-m7 && ctest --preset cortex-m7
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# Compiler checks cannot link without the board's start-up code.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(SEXTANT_TARGET "cortex-m7" CACHE STRING "Target the build is for" FORCE)

# The M7 of the MPS2 AN500 has the double-precision FPU (fpv5-d16): the
# planner's doubles run in hardware, as on x86 and aarch64.
set(SEXTANT_M7_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${SEXTANT_M7_CPU_FLAGS} -ffunction-sections -fdata-sections")
# -Wno-psabi: silences the note that GCC 7.1 changed how spans are passed (no
# ABI mixing here: everything is built with this compiler).
set(CMAKE_CXX_FLAGS_INIT "${SEXTANT_M7_CPU_FLAGS} -ffunction-sections -fdata-sections -Wno-psabi")
set(CMAKE_ASM_FLAGS_INIT "${SEXTANT_M7_CPU_FLAGS}")
# rdimon: newlib's semihosting syscalls (console, files, exit code).
# -nostartfiles: the board's start-up code replaces crt0/crti/crtbegin.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${SEXTANT_M7_CPU_FLAGS} --specs=rdimon.specs -nostartfiles -Wl,--gc-sections")

set(CMAKE_CROSSCOMPILING_EMULATOR "${CMAKE_CURRENT_LIST_DIR}/qemu-mps2-an500.sh" CACHE STRING "" FORCE)

set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

include(${CMAKE_CURRENT_LIST_DIR}/cross-common.cmake)
