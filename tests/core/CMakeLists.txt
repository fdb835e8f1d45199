# Every tests/core/test_*.cpp is its own small binary linked against core only,
# so these are also the suites that run on the cross targets. The
# information-space suites (test_infospace_*.cpp) link sextant_infospace,
# the part of core that uses Eigen.
file(GLOB SEXTANT_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${SEXTANT_CORE_TESTS})
  get_filename_component(stem ${source} NAME_WE)
  if(stem STREQUAL "test_thread_count_equality" OR stem STREQUAL "test_exact_adaptive_threads"
     OR stem STREQUAL "test_focused_threads")
    # The Linux targets' thread pool (firmware/threads) against the serial
    # planners; the MCU has no threads.
    if(TARGET sextant_threads)
      sextant_add_test(core_${stem} SOURCES ${source} LIBS sextant_core sextant_threads LABELS core)
      if(SEXTANT_TARGET STREQUAL "aarch64")
        # The onboard computers have 4 to 12 cores: 4 threads as well, under qemu-aarch64.
        set_tests_properties(core_${stem} PROPERTIES ENVIRONMENT "SEXTANT_TEST_THREADS=4")
      endif()
    endif()
  elseif(stem MATCHES "^test_infospace")
    sextant_add_test(core_${stem} SOURCES ${source} LIBS sextant_infospace LABELS core)
  else()
    sextant_add_test(core_${stem} SOURCES ${source} LIBS sextant_core LABELS core)
  endif()
endforeach()

# The capacity limits of the planners' profiles (sparse/profile_limits.hpp,
# pomdp/exact_profiles.hpp, firmware/profile.hpp): a profile one past a
# limit must not compile, and the compiler must name the limit; every
# capacity at its limit compiles. The compiler runs as the test (host only).
if(SEXTANT_TARGET STREQUAL "host")
  set(limits_source ${CMAKE_CURRENT_SOURCE_DIR}/limits/profile_over_limit.cpp)
  set(limits_compile ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/core/include
      -I${PROJECT_SOURCE_DIR}/hal/include -I${PROJECT_SOURCE_DIR}/firmware/include
      -I${PROJECT_SOURCE_DIR}/apps/beacon/include)
  add_test(NAME core_profile_limits_at_limit COMMAND ${limits_compile} -DSPARSE_PARTICLES=65536 -DSPARSE_ACTIONS=16
           -DSPARSE_DEPTH=255 -DSPARSE_STORED_DEPTH=255 -DEXACT_ACTIONS=32767 -DEXACT_DEPTH=255
           -DFIRMWARE_ACTIONS=8 -DFIRMWARE_FILTER_PARTICLES=100 ${limits_source})
  set_tests_properties(core_profile_limits_at_limit PROPERTIES LABELS core)
  # name | definitions | what the compiler must say
  set(limit_cases
    "particles|-DSPARSE_PARTICLES=65537|kMaxParticles: SparseEngine::Level::pick is 16-bit"
    "actions|-DSPARSE_ACTIONS=17|kMaxActions: AdaptiveSparsePlanner's beta_mask holds 16 actions"
    "depth|-DSPARSE_DEPTH=256|kMaxDepth: TreeNode::depth is 8-bit"
    "stored_depth|-DSPARSE_STORED_DEPTH=4|kMaxStoredDepth: at most kMaxDepth"
    "exact_actions|-DEXACT_ACTIONS=32768|kMaxActions: PropagatedNode::action is 16-bit"
    "exact_depth|-DEXACT_DEPTH=256|kMaxDepth: PosteriorNode::depth is 8-bit"
    "beacon_actions|-DFIRMWARE_ACTIONS=3|kMaxActions: the application's actions must fit the profile"
    "filter_particles|-DFIRMWARE_FILTER_PARTICLES=101|filter_particles: at most kMaxFilterParticles")
  foreach(case IN LISTS limit_cases)
    string(REPLACE "|" ";" fields "${case}")
    list(GET fields 0 limit_name)
    list(GET fields 1 limit_definition)
    list(GET fields 2 limit_message)
    add_test(NAME core_profile_limit_${limit_name} COMMAND ${limits_compile} ${limit_definition} ${limits_source})
    set_tests_properties(core_profile_limit_${limit_name} PROPERTIES LABELS core
                         PASS_REGULAR_EXPRESSION "static assertion failed: ${limit_message}")
  endforeach()
endif()
