# Closed-loop simulation on SUNDIALS CVODE.
add_library(afsmc_sim STATIC cvode_integrator.cpp closed_loop.cpp plant_ode.cpp metrics.cpp run_scenario.cpp monte_carlo.cpp result_io.cpp)
target_link_libraries(afsmc_sim PUBLIC afsmc_control SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared Threads::Threads)
