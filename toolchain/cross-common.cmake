# Shared by the cross toolchain files.
#
# doctest is Debian's host package in /usr/include/doctest. Adding /usr/include
# itself to a cross build would put the host's libc headers in front of the
# target's, so the cross builds see doctest through a directory that holds only
# a link to it. (tests/CMakeLists.txt finds doctest as SEXTANT_DOCTEST_DIR; a
# cache value set here takes precedence over its search.)
if(CMAKE_BINARY_DIR AND EXISTS /usr/include/doctest/doctest.h)
  set(_sextant_cross_include ${CMAKE_BINARY_DIR}/cross-include)
  if(NOT EXISTS ${_sextant_cross_include}/doctest/doctest.h)
    file(MAKE_DIRECTORY ${_sextant_cross_include})
    file(CREATE_LINK /usr/include/doctest ${_sextant_cross_include}/doctest SYMBOLIC)
  endif()
  set(SEXTANT_DOCTEST_DIR ${_sextant_cross_include} CACHE PATH "doctest include root (cross builds)" FORCE)
  # A system directory, as /usr/include is on the host: the test's own
  # -Werror flags must not judge doctest's macros (GCC keeps a directory
  # system when it is also given with -I).
  string(APPEND CMAKE_CXX_FLAGS_INIT " -isystem ${_sextant_cross_include}")
endif()

# Eigen: the same host headers (target-independent), also as a system
# directory (toolchain/cmake/eigen.cmake finds them for cross builds).
if(EXISTS /usr/include/eigen3/Eigen/Core)
  string(APPEND CMAKE_CXX_FLAGS_INIT " -isystem /usr/include/eigen3")
endif()
