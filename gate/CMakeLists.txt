# The gate: judges a campaign's results (and a baseline's metrics) into test cases and one verdict, with the
# proof logs' re-check; renders its verdict as JUnit XML and a pull-request summary.
add_library(afsmc_gate STATIC gate.cpp gate_certificates.cpp scope.cpp baseline.cpp gate_text.cpp certificates_text.cpp proof_log_citations.cpp)
target_link_libraries(afsmc_gate PUBLIC afsmc_campaign afsmc_check)
