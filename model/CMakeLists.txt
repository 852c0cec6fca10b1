add_library(afsmc_model STATIC parameters.cpp model.cpp structural_checks.cpp)
target_link_libraries(afsmc_model PUBLIC afsmc_common)
