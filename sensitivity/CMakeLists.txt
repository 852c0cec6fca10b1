# The sensitivity campaign: seeded controller faults and harmless changes through the gate without a baseline.
add_library(afsmc_sensitivity STATIC faults.cpp harmless.cpp staged_gate.cpp campaign.cpp)
target_link_libraries(afsmc_sensitivity PUBLIC afsmc_reports)
