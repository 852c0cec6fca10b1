# Proof obligations for eqs. (5)-(10) and Ipopt worst-case searches.
add_library(afsmc_proofs STATIC
  closed_loop.cpp ipopt_clock.cpp ipopt_problem.cpp region_point.cpp search.cpp search_evidence.cpp search_ledger.cpp
  o5_lyapunov_candidate.cpp o6_o8_identities.cpp o9_bound.cpp o10_gain.cpp own_argument.cpp prove.cpp)
target_link_libraries(afsmc_proofs PUBLIC afsmc_control PkgConfig::IPOPT)
