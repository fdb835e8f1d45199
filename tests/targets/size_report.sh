#!/usr/bin/env bash
# The firmware image's memory footprint: text, data, bss (arm-none-eabi-size)
# and the RAM it needs (data + bss + the stack reserve), checked against the
# MCU's RAM.
#   size_report.sh SIZE IMAGE RAM_BUDGET STACK_RESERVE
set -euo pipefail
size_tool=$1
image=$2
budget=$3
stack=$4
"$size_tool" -A -d "$image" | grep -E '^(\.isr_vector|\.text|\.ARM|\.init_array|\.fini_array|\.data|\.bss)' || true
read -r text data bss _ < <("$size_tool" -B -d "$image" | tail -1)
ram=$((data + bss + stack))
echo "size report: text $text, data $data, bss $bss bytes; RAM = data + bss + stack reserve $stack = $ram of $budget bytes ($((ram * 100 / budget))%)"
if [ "$ram" -gt "$budget" ]; then
  echo "FAIL: the image needs more RAM than the MCU has" >&2
  exit 1
fi
