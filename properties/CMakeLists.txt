# Property-based suite: generators and properties shared by tests and `afsmc check`.
add_library(afsmc_properties STATIC case_classes.cpp case_oracle.cpp cases.cpp generators.cpp property.cpp suite_config.cpp model_properties.cpp
            fuzzy_properties.cpp law_properties.cpp loop_properties.cpp numerics_properties.cpp properties.cpp)
target_link_libraries(afsmc_properties PUBLIC afsmc_control afsmc_sim afsmc_proofs afsmc_study rapidcheck)
