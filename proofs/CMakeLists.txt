# Proof obligations for eqs. (5)-(10) and Ipopt worst-case searches.
add_library(afsmc_proofs STATIC
  closed_loop.cpp dense_ldlt.cpp ipopt_clock.cpp ipopt_problem.cpp region_point.cpp search.cpp search_evidence.cpp
  search_ledger.cpp o5_lyapunov_candidate.cpp o6_o8_identities.cpp o9_bound.cpp o10_gain.cpp own_argument.cpp prove.cpp)
target_link_libraries(afsmc_proofs PUBLIC afsmc_control PkgConfig::IPOPT)

# The KKT solver Ipopt loads at run time through its MA27 interface (ipopt_problem.cpp names its path).
add_library(afsmc_kkt_solver SHARED ma27_interface.cpp dense_ldlt.cpp)
target_include_directories(afsmc_kkt_solver PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(afsmc_proofs afsmc_kkt_solver)
target_compile_definitions(afsmc_proofs PRIVATE AFSMC_KKT_SOLVER_LIBRARY="$<TARGET_FILE:afsmc_kkt_solver>")
