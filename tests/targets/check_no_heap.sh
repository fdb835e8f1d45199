#!/usr/bin/env bash
# The post-link symbol check (ArduPilot style): fails if the image links an
# allocator or exception machinery.
#   check_no_heap.sh NM IMAGE
set -euo pipefail
nm_tool=$1
image=$2
symbols=$("$nm_tool" -C "$image" | awk '{ $1 = ""; if (NF > 2) $2 = ""; print }' | sed 's/^ *//')
forbidden=$(printf '%s\n' "$symbols" | grep -E '^(malloc|free|calloc|realloc|_malloc_r|_free_r|_sbrk|_sbrk_r)$|^operator new|^__cxa_throw$|^__cxa_allocate_exception$|^std::__throw_' || true)
if [ -n "$forbidden" ]; then
  echo "FAIL: $image links heap or exception symbols:" >&2
  printf '  %s\n' $forbidden >&2
  exit 1
fi
echo "ok: $image links no malloc, free, _sbrk, operator new, __cxa_throw, std::__throw_*"
