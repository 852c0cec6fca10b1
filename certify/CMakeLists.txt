# Certified enclosures: interval branch-and-bound over the proof region, sound norms, certificates.
add_library(afsmc_certify STATIC
  branch_bound.cpp proof_log.cpp proof_log_json.cpp shared_run.cpp norms.cpp region_enclosure.cpp problems_matrix.cpp problems_reduced.cpp problems_closed_loop.cpp certify.cpp certificate_registry.cpp
  problems_reaching.cpp reaching.cpp settling.cpp entry_time.cpp composition.cpp sampled_data.cpp gain_search.cpp point_conditions.cpp margins.cpp)
target_link_libraries(afsmc_certify PUBLIC afsmc_proofs Threads::Threads)
