add_library(afsmc_control STATIC controller_names.cpp fuzzy_slope.cpp validate.cpp trajectory.cpp disturbance.cpp
            sum_of_sines.cpp)
target_link_libraries(afsmc_control PUBLIC afsmc_model PRIVATE PkgConfig::SLEEF)
