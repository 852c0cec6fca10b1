include(Catch)
# A law registered from the test tree through the product's one line (control/law.hpp): the negative control
# of the Slotine–Li argument, with C dropped.
afsmc_register_law(tests/laws/slotine_li_without_coriolis.hpp afsmc::tests::SlotineLiWithoutCoriolis)
set(AFSMC_TEST_OPTIMIZATION "-O2" CACHE STRING "Optimisation flag of the test executables' own code (below)")
option(AFSMC_LONG_TESTS "Also register the long campaigns (Catch2 tag [long], ctest label long)" OFF)

# One Catch2 main for every test executable, compiled once.
add_library(afsmc_catch_main OBJECT catch_main.cpp)
target_link_libraries(afsmc_catch_main PUBLIC Catch2::Catch2 afsmc_headers afsmc_source_dir)
# Catch2's runner is not a hot loop: -O1 compiles it in 17 s of CPU instead of 28 s at -O3 (not -O0:
# the out-of-line std:: code it shares with the libraries may be the copy the linker keeps).
target_compile_options(afsmc_catch_main PRIVATE -O1)

# Seconds of a test file's longest case under `ctest -j2` (2 cores, the session of docs/performance.md
# "Test-suite time"): ctest -j starts these files' tests first (COST), so no long test is left for the end
# while the other core idles. A fresh clone has no cost data of ctest's own; the others run after these.
set(AFSMC_TEST_COST_test_campaign_shards 21)
set(AFSMC_TEST_COST_test_certify_shared_run 19)
set(AFSMC_TEST_COST_test_reports_committed 18)
set(AFSMC_TEST_COST_test_check_certificates 12)
set(AFSMC_TEST_COST_test_cli_reliability 10)
set(AFSMC_TEST_COST_test_certify_gain_search 8)
set(AFSMC_TEST_COST_test_certify_sampled 6)
set(AFSMC_TEST_COST_test_campaign_determinism 6)
set(AFSMC_TEST_COST_test_gate_cli 4)
set(AFSMC_TEST_COST_test_proofs_obligations 3)
set(AFSMC_TEST_COST_test_gate_fault_injection 3)
set(AFSMC_TEST_COST_test_properties_threads 3)

# Each tests/test_<folder>_<what>.cpp is named after the product folder it tests and keeps its own ctest names
# ("test_model_dynamics: <case>") and its own build target name (.ci/run builds some for the sanitizers), but
# the files of one folder link into one executable tests_<folder>, compiled in unity batches: a test file's own
# code is a fraction of the ≈ 2 s its headers take, and one link per area instead of per file. Catch2's -# tags
# each case with its file ([#test_model_dynamics]), which selects a file's cases from its area's executable.
# Names local to a test file (anonymous namespaces) and TEST_CASE names must therefore be unique within the
# area. The one exception: test_cross_implementation compares the simulator, the proofs and the properties on
# the same law, so it names no single folder; it runs with the law's folder, control.
set(AFSMC_TEST_FOLDERS
    campaign certify check cli common control enclose gate model proofs properties reports sensitivity simulation
    study tuning)
function(afsmc_test_area name out)
  if(name STREQUAL "test_cross_implementation")
    set(${out} control PARENT_SCOPE)
    return()
  endif()
  foreach(folder IN LISTS AFSMC_TEST_FOLDERS)
    if(name MATCHES "^test_${folder}_")
      set(${out} ${folder} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "tests/${name}.cpp: name it test_<folder>_<what>.cpp after the product folder it tests "
                      "(one of: ${AFSMC_TEST_FOLDERS}; tests/CMakeLists.txt afsmc_test_area)")
endfunction()

file(GLOB AFSMC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(AFSMC_TEST_AREAS "")
foreach(src IN LISTS AFSMC_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  afsmc_test_area(${name} area)
  list(APPEND AFSMC_TEST_AREA_${area} ${src})
  list(APPEND AFSMC_TEST_AREA_NAMES_${area} ${name})
  list(APPEND AFSMC_TEST_AREAS ${area})
endforeach()
list(REMOVE_DUPLICATES AFSMC_TEST_AREAS)

foreach(area IN LISTS AFSMC_TEST_AREAS)
  set(exe tests_${area})
  add_executable(${exe} ${AFSMC_TEST_AREA_${area}} $<TARGET_OBJECTS:afsmc_catch_main>)
  target_link_libraries(${exe} PRIVATE afsmc_lib_all afsmc_source_dir Catch2::Catch2 rapidcheck rapidcheck_catch)
  set_target_properties(${exe} PROPERTIES UNITY_BUILD ${AFSMC_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 5)
  # -O2, not -O1: the header templates a test instantiates (GradInterval's operators, Dual, the model on
  # intervals) are weak symbols, and the linker keeps the test object's copy, so the -O3 libraries ran the
  # test's -O1 code of their own hot loops (tests_certify: 0.75x CPU at -O2). Measured without ccache, all
  # test executables: 301 s of build CPU at -O2 against 247 s at -O1; ctest -j2 with this change alone
  # 133 s against 164 s (single runs; the paired figures in docs/performance.md "Test-suite time"). A precompiled header of Catch2, rapidcheck, Eigen
  # and JSON took less off than it costs to build, so not kept. The sanitized build of .ci/run compiles
  # everything at -O1, the tests too (AFSMC_TEST_OPTIMIZATION).
  target_compile_options(${exe} PRIVATE ${AFSMC_TEST_OPTIMIZATION})
  foreach(name IN LISTS AFSMC_TEST_AREA_NAMES_${area})
    add_custom_target(${name} DEPENDS ${exe})
    set(cost "")
    if(DEFINED AFSMC_TEST_COST_${name})
      set(cost COST ${AFSMC_TEST_COST_${name}})
    endif()
    # --warn NoTests: a test name that matches nothing (e.g. one cut at a ';') fails instead of passing.
    catch_discover_tests(${exe} TEST_SPEC "-#" "[#${name}]~[long]" TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests
                         PROPERTIES ENVIRONMENT "AFSMC_SOURCE_DIR=${CMAKE_SOURCE_DIR}" ${cost})
    if(AFSMC_LONG_TESTS)
      catch_discover_tests(${exe} TEST_SPEC "-#" "[#${name}][long]" TEST_PREFIX "long ${name}: " EXTRA_ARGS
                           --warn NoTests PROPERTIES LABELS long)
    endif()
  endforeach()
endforeach()
