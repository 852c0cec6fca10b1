# Closed-loop simulation on SUNDIALS CVODE.
add_library(afsmc_sim STATIC cvode_integrator.cpp closed_loop.cpp plant_ode.cpp metrics.cpp run_scenario.cpp monte_carlo.cpp result_io.cpp)
target_link_libraries(afsmc_sim PUBLIC afsmc_control SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared Threads::Threads)
# No loop vectorizer here (GCC, -O3): the closed loop's loops are 3 and 6 long (the RK4 stages, mat_vec) over
# vectors just stored one coefficient at a time, and their two-at-a-time reads wait for those stores to retire
# (no store forwarding). Measured: 4 % of a closed-loop run (docs/performance.md). Not a change of a bit:
# without -ffast-math the vectorizer may not reorder floating-point operations.
target_compile_options(afsmc_sim PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-tree-loop-vectorize>)
