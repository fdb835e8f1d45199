#!/usr/bin/env bash
# toolchain/fuzz.sh TARGET SECONDS
#
# Builds the libFuzzer target TARGET (tests/fuzz/CMakeLists.txt, clang-14),
# runs it for SECONDS seconds (one job, -timeout=2: an input that takes more
# than 2 s is reported as a hang; memory above 4 GiB as out-of-memory, since a
# .POMDP file may declare up to 1 GiB of tables) on its kept corpus
# tests/fuzz/corpus/TARGET,
# then merges into that corpus the new inputs that add coverage (-merge=1,
# counting edges only).
# TARGET is one of: frame_decoder mission_upload cassandra scenario deploy_prior.
# The run's output is kept in build/fuzz/TARGET.log; a crash, hang, leak or
# sanitizer report leaves its input in build/fuzz/artifacts/TARGET/ and makes
# the script exit non-zero (after the merge). Extra arguments after SECONDS
# are passed to the fuzzer.
set -euo pipefail
cd "$(dirname "$0")/.."

targets="frame_decoder mission_upload cassandra scenario deploy_prior"
if [ $# -lt 2 ] || ! [[ " $targets " == *" $1 "* ]] || ! [[ "$2" =~ ^[0-9]+$ ]]; then
  echo "usage: toolchain/fuzz.sh TARGET SECONDS [libFuzzer options...]  (TARGET: ${targets// /, })" >&2
  exit 2
fi
target=$1
seconds=$2
shift 2

# FUZZ_NO_BUILD=1 runs the target as last built (while its sources change).
if [ -z "${FUZZ_NO_BUILD:-}" ]; then
  cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
  cmake --build build/fuzz --target "fuzz_$target" -j "${JOBS:-2}"
fi

corpus=tests/fuzz/corpus/$target
new=build/fuzz/new/$target
artifacts=build/fuzz/artifacts/$target
log=build/fuzz/$target.log
mkdir -p "$new" "$artifacts"

status=0
"build/fuzz/fuzz_$target" "$new" "$corpus" -max_total_time="$seconds" -timeout=2 -rss_limit_mb=4096 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$@" 2>&1 | tee "$log" || status=$?

# Keep only what adds coverage to the kept corpus: new edges (-use_counters=0;
# new hit counts of known edges would keep thousands of near-duplicates).
"build/fuzz/fuzz_$target" -merge=1 -use_counters=0 "$corpus" "$new" 2>&1 | tail -n 2
echo "fuzz.sh: $target: $(ls "$corpus" | wc -l) corpus files; the run's output is in $log" >&2
exit "$status"
