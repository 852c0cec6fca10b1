include(Catch)
# A law registered from the test tree through the product's one line (control/law.hpp): the negative control
# of the Slotine–Li argument, with C dropped.
afsmc_register_law(tests/laws/slotine_li_without_coriolis.hpp afsmc::tests::SlotineLiWithoutCoriolis)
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
set(AFSMC_TEST_COST_test_proofs_obligations 22)
set(AFSMC_TEST_COST_test_certify_composition 19)
set(AFSMC_TEST_COST_test_certify_sampled 20)
set(AFSMC_TEST_COST_test_gate_fault_injection 4)
set(AFSMC_TEST_COST_test_campaign_determinism 28)
set(AFSMC_TEST_COST_test_gate_cli 12)
set(AFSMC_TEST_COST_test_reports_committed 11)
set(AFSMC_TEST_COST_test_certify_reduced 10)
set(AFSMC_TEST_COST_test_certify_reaching 6)
set(AFSMC_TEST_COST_test_certify_gain_search 14)
set(AFSMC_TEST_COST_test_properties_threads 4)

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
  # -O1, as for the runner: a test's own code is set-up and assertions, the numeric work runs in the -O3
  # libraries. Measured on 12 test files, one after another on an idle machine: 107 s of CPU at -O3, 79 s
  # at -O1 (0.74x; a precompiled header of Catch2, rapidcheck, Eigen and JSON on top: 74 s, less than it
  # costs to build, so not kept); ctest takes as long as before (61 s both).
  target_compile_options(${exe} PRIVATE -O1)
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
