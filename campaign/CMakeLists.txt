# The campaign: runs the checks, proofs, certificates, simulations and experiments of a study and gathers
# their evidence into Results; shards, merges and reads back campaign parts.
add_library(afsmc_campaign STATIC
  results.cpp groups.cpp certificate_results.cpp collect.cpp gating_groups.cpp claims.cpp errata_experiments.cpp
  entry_times.cpp enclosures.cpp monte_carlo_comparison.cpp tuning_evidence.cpp campaign.cpp campaign_part.cpp
  evidence_from_json.cpp proof_logs.cpp provenance.cpp)
target_link_libraries(afsmc_campaign PUBLIC afsmc_common afsmc_model afsmc_control afsmc_study afsmc_sim
                      afsmc_proofs afsmc_certify afsmc_enclose afsmc_check afsmc_properties afsmc_tuning PkgConfig::IPOPT)
# The git commit when the build was configured: the fallback when `git` cannot be run at report time.
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse HEAD OUTPUT_VARIABLE AFSMC_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE afsmc_git_rc)
if(NOT afsmc_git_rc EQUAL 0)
  set(AFSMC_GIT_COMMIT "")
endif()
set_source_files_properties(provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "AFSMC_VERSION=\"${PROJECT_VERSION}\";AFSMC_GIT_COMMIT_AT_CONFIGURE=\"${AFSMC_GIT_COMMIT}\";AFSMC_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
