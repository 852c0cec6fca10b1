# Validated enclosures of closed-loop runs: Taylor series with remainder, Lohner's coordinate change.
add_library(afsmc_enclose STATIC lohner.cpp sampled_enclosure.cpp run_claims.cpp edge_straddle.cpp)
target_link_libraries(afsmc_enclose PUBLIC afsmc_certify afsmc_control afsmc_model)
