#!/usr/bin/env bash
# Runs a bare-metal Cortex-M7 ELF on qemu's MPS2 AN500 board and returns the
# program's exit code (semihosting SYS_EXIT carries it back as qemu's).
# The program's stdout/stderr are the semihosting console (this terminal).
#   toolchain/qemu-mps2-an500.sh program.elf
# SEXTANT_QEMU_TIMEOUT (seconds, default 900): a hung program fails instead of
# blocking ctest forever.
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: $0 program.elf" >&2
  exit 2
fi
elf=$1
shift
if [ $# -gt 0 ]; then
  # Semihosting passes no argv here; refuse rather than silently ignore.
  echo "$0: program arguments are not supported on mps2-an500 ($*)" >&2
  exit 2
fi
exec timeout "${SEXTANT_QEMU_TIMEOUT:-900}" qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic \
  -monitor none -serial none \
  -semihosting-config enable=on,target=native -kernel "$elf"
