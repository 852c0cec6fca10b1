# The search over the parameters the paper leaves unstated: afsmc tune.
add_library(afsmc_tuning STATIC parameter_space.cpp evaluate.cpp search.cpp pareto.cpp sweep.cpp tune.cpp)
target_link_libraries(afsmc_tuning PUBLIC afsmc_sim afsmc_study)
