cmake_minimum_required(VERSION 3.25)
project(afsmc_verify VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulations and searches are numeric hot loops.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# ccache, when installed, makes rebuilds across work trees cheap; nothing depends on it.
find_program(AFSMC_CCACHE ccache)
if(AFSMC_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${AFSMC_CCACHE})
endif()

option(AFSMC_WERROR "Treat warnings as errors (on in CI)" OFF)
option(AFSMC_BUILD_BENCHMARKS "Build Google Benchmark targets (scripts/setup.sh --bench, and in CI)" OFF)

# Sanitizers for every target of this project, e.g. -DAFSMC_SANITIZE=address,undefined (in a build
# directory of its own: .ci/run uses build-sanitize). Any report aborts the process, so a test fails.
set(AFSMC_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
if(AFSMC_SANITIZE)
  add_compile_options(-fsanitize=${AFSMC_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${AFSMC_SANITIZE} -fno-sanitize-recover=all)
endif()

add_library(afsmc_warnings INTERFACE)
target_compile_options(afsmc_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${AFSMC_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# SLEEF's vector sine for the band-limited noise disturbance (control/sum_of_sines.hpp).
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)

# The source tree root is the include root: #include "model/model.hpp".
add_library(afsmc_headers INTERFACE)
target_include_directories(afsmc_headers INTERFACE ${CMAKE_SOURCE_DIR})
target_link_libraries(afsmc_headers INTERFACE Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json afsmc_warnings)
# Where the shipped configs live, for the tests and the provenance of a report; kept off every other
# translation unit so that their compiler command lines do not depend on where the tree is checked out.
add_library(afsmc_source_dir INTERFACE)
target_compile_definitions(afsmc_source_dir INTERFACE AFSMC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The libraries compile as unity batches of eight files: a file's own code is a fraction of the ≈ 2 s it
# takes to read the headers every file shares (Eigen, Boost's intervals, JSON, the model's templates), so a
# batch costs little more than its largest member. Names local to a file (anonymous namespaces) must then be
# unique within its library. -DAFSMC_UNITY_BUILD=OFF compiles file by file, the tests too (for editing one
# file often; also the check that no file leans on an include an earlier file of its batch made).
option(AFSMC_UNITY_BUILD "Compile the libraries and the test areas in unity batches" ON)
set(CMAKE_UNITY_BUILD ${AFSMC_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
# Control laws beyond the paper's families (control/law.hpp): afsmc_register_law(<header> <type>) is a law's one
# registration line; the list is written after every directory has been read (end of this file).
function(afsmc_register_law header type)
  set_property(GLOBAL APPEND PROPERTY AFSMC_LAWS "${header}|${type}")
endfunction()
target_include_directories(afsmc_headers INTERFACE ${CMAKE_BINARY_DIR}/generated)

add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(control)
add_subdirectory(study)
add_subdirectory(simulation)
add_subdirectory(proofs)
add_subdirectory(certify)
add_subdirectory(enclose)
add_subdirectory(check)
add_subdirectory(properties)
add_subdirectory(campaign)
add_subdirectory(gate)
add_subdirectory(reports)
add_subdirectory(sensitivity)
add_subdirectory(tuning)
# Everything the CLI and the tests link against.
add_library(afsmc_lib_all INTERFACE)
target_link_libraries(afsmc_lib_all INTERFACE afsmc_model afsmc_control afsmc_study afsmc_sim afsmc_proofs
                      afsmc_certify afsmc_enclose afsmc_check afsmc_properties afsmc_campaign afsmc_gate afsmc_reports afsmc_sensitivity afsmc_tuning)

# The CLI batches on its own (cli/CMakeLists.txt); a test or benchmark executable is one file.
set(CMAKE_UNITY_BUILD OFF)
add_subdirectory(cli)

enable_testing()
add_subdirectory(tests)
if(AFSMC_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()

# The registered laws (control/law_registry.hpp includes this list), rewritten only when it changes.
get_property(afsmc_laws GLOBAL PROPERTY AFSMC_LAWS)
set(afsmc_law_includes "")
set(afsmc_law_types "")
foreach(entry IN LISTS afsmc_laws)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 header)
  list(GET parts 1 type)
  string(APPEND afsmc_law_includes "#include \"${header}\"\n")
  list(APPEND afsmc_law_types "${type}")
endforeach()
list(JOIN afsmc_law_types ", " afsmc_law_list)
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/afsmc_generated/registered_laws.hpp CONTENT
     "#pragma once\n// Written by CMakeLists.txt from the afsmc_register_law lines; do not edit.\n#include \"control/law.hpp\"\n${afsmc_law_includes}\nnamespace afsmc::control {\nusing RegisteredLaws = LawList<${afsmc_law_list}>;\n}\n"
     @ONLY)
