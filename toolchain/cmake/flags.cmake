# Compiler flags shared by every room.
#
# All code: C++20, strict warnings in the PX4 style, warnings are errors.
# (-Wnull-dereference is left out: at -O2 GCC 12 reports false positives inside
# libstdc++ stream code.)
# core/ and firmware/ (sextant_embedded_flags): no exceptions, no RTTI, no
# thread-safe statics (they pull in a lock on bare metal). Every target: no
# floating-point contraction, so that fused multiply-adds do not make aarch64
# and x86 results disagree (docs/architecture.md, "Determinism").
# Every target: no errno from math functions (nothing reads it; it keeps sqrt a
# single instruction) and the "cheap" vectoriser cost model (GCC 12's -O2
# default, "very-cheap", skips any loop whose trip count is not a multiple of
# the vector width, such as the deepest level's C-reward loops). Neither flag
# changes a result: GCC never reorders floating-point sums without -ffast-math.

add_library(sextant_warnings INTERFACE)
target_compile_options(sextant_warnings INTERFACE
  -Wall -Wextra -Werror -Wshadow -Wdouble-promotion -Wfloat-equal
  -Wnon-virtual-dtor -Wcast-align -Wformat=2
  -Wimplicit-fallthrough -Wmisleading-indentation
  -ffp-contract=off -fno-math-errno -fvect-cost-model=cheap)

add_library(sextant_embedded_flags INTERFACE)
target_compile_options(sextant_embedded_flags INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>)


if(SEXTANT_SANITIZE)
  if(NOT SEXTANT_TARGET STREQUAL "host")
    message(FATAL_ERROR "SEXTANT_SANITIZE is for host builds only")
  endif()
  # No vptr check: it needs RTTI, and core/ and firmware/ are built without it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
