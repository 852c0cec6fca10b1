# Proof obligations for eqs. (5)-(10) and Ipopt worst-case searches (issue 5).
add_library(afsmc_proofs STATIC ipopt_problem.cpp)
target_link_libraries(afsmc_proofs PUBLIC afsmc_control PkgConfig::IPOPT)
