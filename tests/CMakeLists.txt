include(Catch)
option(AFSMC_LONG_TESTS "Also register the long campaigns (Catch2 tag [long], ctest label long)" OFF)

# One Catch2 main for every test executable, compiled once.
add_library(afsmc_catch_main OBJECT catch_main.cpp)
target_link_libraries(afsmc_catch_main PUBLIC Catch2::Catch2 afsmc_headers afsmc_source_dir)
# Catch2's runner is not a hot loop: -O1 compiles it in 17 s of CPU instead of 28 s at -O3 (not -O0:
# the out-of-line std:: code it shares with the libraries may be the copy the linker keeps).
target_compile_options(afsmc_catch_main PRIVATE -O1)

# Seconds of an executable's longest test case (idle 2-core machine): ctest -j starts these executables'
# tests first (COST), so no long test is left for the end while the other core idles. Others: ctest's own
# cost data from earlier runs.
set(AFSMC_TEST_COST_test_proof_obligations 22)
set(AFSMC_TEST_COST_test_certify_composition 19)
set(AFSMC_TEST_COST_test_certify_sampled 20)
set(AFSMC_TEST_COST_test_fault_injection 4)
set(AFSMC_TEST_COST_test_report_determinism 28)
set(AFSMC_TEST_COST_test_gate_cli 12)
set(AFSMC_TEST_COST_test_report_committed 11)
set(AFSMC_TEST_COST_test_certify_reduced 10)
set(AFSMC_TEST_COST_test_certify_reaching 6)
set(AFSMC_TEST_COST_test_certify_gain_search 14)
set(AFSMC_TEST_COST_test_prop_threads 4)

# Each tests/test_*.cpp is one executable; its TEST_CASEs are registered with ctest one by one.
file(GLOB AFSMC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS AFSMC_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  set(cost "")
  if(DEFINED AFSMC_TEST_COST_${name})
    set(cost COST ${AFSMC_TEST_COST_${name}})
  endif()
  add_executable(${name} ${src} $<TARGET_OBJECTS:afsmc_catch_main>)
  target_link_libraries(${name} PRIVATE afsmc_lib_all afsmc_source_dir Catch2::Catch2 rapidcheck rapidcheck_catch)
  # -O1, as for the runner: a test's own code is set-up and assertions, the numeric work runs in the -O3
  # libraries. Measured on 12 test files, one after another on an idle machine: 107 s of CPU at -O3, 79 s
  # at -O1 (0.74x; a precompiled header of Catch2, rapidcheck, Eigen and JSON on top: 74 s, less than it
  # costs to build, so not kept); ctest takes as long as before (61 s both).
  target_compile_options(${name} PRIVATE -O1)
  # --warn NoTests: a test name that matches nothing (e.g. one cut at a ';') fails instead of passing.
  catch_discover_tests(${name} TEST_SPEC "~[long]" TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests
                       PROPERTIES ENVIRONMENT "AFSMC_SOURCE_DIR=${CMAKE_SOURCE_DIR}" ${cost})
  if(AFSMC_LONG_TESTS)
    catch_discover_tests(${name} TEST_SPEC "[long]" TEST_PREFIX "long ${name}: " EXTRA_ARGS --warn NoTests
                         PROPERTIES LABELS long)
  endif()
endforeach()
