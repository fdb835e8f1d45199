#!/usr/bin/env bash
# Runs a bare-metal Cortex-M7 ELF on qemu's MPS2 AN500 board and returns the
# program's exit code (semihosting SYS_EXIT carries it back as qemu's).
# Arguments after the ELF reach main() through semihosting's command line.
# The program's stdout/stderr are the semihosting console (this terminal).
#   toolchain/qemu-mps2-an500.sh program.elf [args...]
#
# Test cases too big for the board (4 MiB of RAM) are skipped by the test
# binaries themselves (SEXTANT_SKIP_ON_MCU in tests/support/on_mcu.hpp).
# SEXTANT_QEMU_TIMEOUT (seconds, default 900): a hung program fails instead of
# blocking ctest forever.
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: $0 program.elf [args...]" >&2
  exit 2
fi
elf=$1
shift
args=("$@")
name=$(basename "$elf")

# qemu's option syntax: a comma inside a value is written twice.
config="enable=on,target=native,arg=${name//,/,,}"
for a in "${args[@]+"${args[@]}"}"; do
  config+=",arg=${a//,/,,}"
done
exec timeout "${SEXTANT_QEMU_TIMEOUT:-900}" qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic \
  -monitor none -serial none -semihosting-config "$config" -kernel "$elf"
