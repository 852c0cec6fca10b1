# Markdown stability report and the gate.
add_library(afsmc_reports STATIC
  committed_report.cpp text_format.cpp svg_plot.cpp evidence_text.cpp results.cpp results_json.cpp evidence_from_json.cpp provenance.cpp
  claims.cpp errata.cpp errata_experiments.cpp scope.cpp traceability.cpp figures.cpp collect.cpp markdown_blocks.cpp report_sections_checks.cpp
  report_sections_runs.cpp markdown.cpp baseline.cpp gate.cpp gate_certificates.cpp gate_text.cpp certificates_text.cpp report_section_certificates.cpp entry_times.cpp gating_groups.cpp sensitivity_text.cpp
  tuning_evidence.cpp tuning_text.cpp campaign.cpp campaign_part.cpp proof_logs.cpp proof_log_citations.cpp enclosures.cpp
  monte_carlo_comparison.cpp report_section_assumptions.cpp)
target_link_libraries(afsmc_reports PUBLIC afsmc_common afsmc_model afsmc_control afsmc_study afsmc_sim
                      afsmc_proofs afsmc_certify afsmc_enclose afsmc_check afsmc_properties afsmc_tuning PkgConfig::IPOPT)
# The git commit when the build was configured: the fallback when `git` cannot be run at report time.
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse HEAD OUTPUT_VARIABLE AFSMC_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE afsmc_git_rc)
if(NOT afsmc_git_rc EQUAL 0)
  set(AFSMC_GIT_COMMIT "")
endif()
set_source_files_properties(provenance.cpp PROPERTIES COMPILE_DEFINITIONS
  "AFSMC_VERSION=\"${PROJECT_VERSION}\";AFSMC_GIT_COMMIT_AT_CONFIGURE=\"${AFSMC_GIT_COMMIT}\";AFSMC_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")
