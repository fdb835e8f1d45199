#!/usr/bin/env bash
# The lint checks: formatting (.clang-format) and clang-tidy (.clang-tidy).
#
#   toolchain/lint.sh [--fix] [--format-only | --tidy-only] [--scope embedded|all]
#
# 1. clang-format --dry-run -Werror over every tracked *.cpp/*.hpp (with
#    --fix: clang-format -i, which rewrites the files in place).
# 2. clang-tidy over the translation units of the host-debug build
#    (its compile_commands.json; configure it first: cmake --preset host-debug),
#    any finding fails. --scope embedded (the default): the TUs of core/,
#    firmware/ and apps/ (hal/ is header-only; its headers are checked through
#    them); --scope all: every host TU, sim_host/ and tests/ too. Headers of
#    the project are checked where a TU includes them (HeaderFilterRegex). With
#    --fix: clang-tidy -fix applies the fixes it has.
#
# Exits 0 when both are clean, 1 on any finding (the findings are listed,
# then counted per check), 2 on a usage error. SEXTANT_LINT_BUILD names
# another build directory, SEXTANT_LINT_JOBS the parallel clang-tidy jobs
# (default 2), SEXTANT_LINT_CHECKS checks to add to (or, with -name,
# take from) .clang-tidy's, e.g. 'bugprone-*' to see the ones it turns off.
set -euo pipefail
cd "$(dirname "$0")/.."

fix=0
do_format=1
do_tidy=1
scope=embedded
while [ $# -gt 0 ]; do
  case "$1" in
    --fix) fix=1 ;;
    --format-only) do_tidy=0 ;;
    --tidy-only) do_format=0 ;;
    --scope) shift; scope=${1:-} ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "lint.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
case "$scope" in
  embedded) tidy_regex="^$PWD/(core|firmware|apps)/" ;;
  all) tidy_regex="^$PWD/" ;;
  *) echo "lint.sh: --scope: expected embedded or all, got '$scope'" >&2; exit 2 ;;
esac

build=${SEXTANT_LINT_BUILD:-build/host-debug}
jobs=${SEXTANT_LINT_JOBS:-2}
status=0

if [ "$do_format" = 1 ]; then
  if ! command -v clang-format >/dev/null; then
    echo "lint.sh: clang-format not found (apt-get install clang-format)" >&2
    exit 2
  fi
  mapfile -t sources < <(git ls-files '*.cpp' '*.hpp')
  if [ "$fix" = 1 ]; then
    clang-format -i "${sources[@]}"
    echo "format: rewrote ${#sources[@]} files in place" >&2
  else
    format_log=$(mktemp)
    if clang-format --dry-run -Werror "${sources[@]}" 2>"$format_log"; then
      echo "format: ${#sources[@]} files, clean" >&2
    else
      cat "$format_log" >&2
      files=$(grep -oE '^[^:]+:[0-9]+:[0-9]+: error' "$format_log" | cut -d: -f1 | sort -u | wc -l)
      places=$(grep -cE '^[^:]+:[0-9]+:[0-9]+: error' "$format_log" || true)
      echo "format: ${places} places in ${files} of ${#sources[@]} files differ from .clang-format" \
           "(toolchain/lint.sh --fix --format-only rewrites them)" >&2
      status=1
    fi
    rm -f "$format_log"
  fi
fi

if [ "$do_tidy" = 1 ]; then
  if ! command -v run-clang-tidy >/dev/null; then
    echo "lint.sh: run-clang-tidy not found (apt-get install clang-tidy)" >&2
    exit 2
  fi
  if [ ! -f "$build/compile_commands.json" ]; then
    echo "lint.sh: $build/compile_commands.json missing: configure first (cmake --preset host-debug)" >&2
    exit 2
  fi
  tidy_dir=$(mktemp -d)
  tidy_log=$tidy_dir/clang-tidy.log
  # The build's flags are GCC's: clang refuses -fvect-cost-model=cheap (a
  # copy of the database without it is used) and does not know some warning
  # options, and the project's -Werror would turn clang's own diagnostics
  # into errors that hide the check names.
  python3 - "$build/compile_commands.json" "$tidy_dir/compile_commands.json" <<'PY'
import json, sys
entries = json.load(open(sys.argv[1]))
for e in entries:
    if "command" in e:
        e["command"] = e["command"].replace(" -fvect-cost-model=cheap", "")
    if "arguments" in e:
        e["arguments"] = [a for a in e["arguments"] if a != "-fvect-cost-model=cheap"]
json.dump(entries, open(sys.argv[2], "w"))
PY
  args=(-p "$tidy_dir" -j "$jobs" -quiet
        -extra-arg=-Wno-unknown-warning-option -extra-arg=-Wno-ignored-optimization-argument
        -extra-arg=-Wno-unused-command-line-argument -extra-arg=-Wno-error)
  [ "$fix" = 1 ] && args+=(-fix)
  [ -n "${SEXTANT_LINT_CHECKS:-}" ] && args+=(-checks="$SEXTANT_LINT_CHECKS")
  start=$SECONDS
  # run-clang-tidy always asks for colours: they are taken out again.
  if run-clang-tidy "${args[@]}" "$tidy_regex" 2>&1 | sed 's/\x1b\[[0-9;]*m//g' >"$tidy_log"; then
    tidy_ok=1
  else
    tidy_ok=0
  fi
  # One line per finding: a header's finding is reported by every TU that
  # includes it, so the same place is counted once.
  findings=$(grep -E '^/.*:[0-9]+:[0-9]+: (warning|error): .*\[[A-Za-z0-9.,-]+\]$' "$tidy_log" |
             sed 's/,-warnings-as-errors\]$/]/; s/: error: /: warning: /' | sort -u || true)
  tus=$(python3 -c 'import json, re, sys
print(sum(1 for e in json.load(open(sys.argv[1])) if re.search(sys.argv[2], e["file"])))' \
        "$tidy_dir/compile_commands.json" "$tidy_regex")
  if [ -n "$findings" ]; then
    printf '%s\n' "$findings" | sed "s|^$PWD/||"
    echo "clang-tidy: findings per check (each place once):" >&2
    printf '%s\n' "$findings" | grep -oE '\[[A-Za-z0-9.,-]+\]$' | tr -d '[]' | sort | uniq -c | sort -rn >&2
    count=$(printf '%s\n' "$findings" | wc -l)
    echo "clang-tidy: $count findings in $tus TUs (scope $scope), $((SECONDS - start)) s" >&2
    status=1
  elif [ "$tidy_ok" = 0 ]; then
    grep -v '^clang-tidy-[0-9]* \|^[0-9]* warnings\? generated' "$tidy_log" | head -50 >&2
    echo "clang-tidy: failed without a finding it could name (above)" >&2
    status=1
  else
    echo "clang-tidy: $tus TUs (scope $scope), clean, $((SECONDS - start)) s" >&2
  fi
  rm -rf "$tidy_dir"
fi

exit "$status"
