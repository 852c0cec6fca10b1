add_library(afsmc_control STATIC controller_names.cpp fuzzy_slope.cpp validate.cpp trajectory.cpp disturbance.cpp
            sum_of_sines.cpp)
target_link_libraries(afsmc_control PUBLIC afsmc_model PRIVATE PkgConfig::SLEEF)
# The noise's four-lane sine kernel (control/sum_of_sines.hpp): x86-64 only, the one file built for AVX,
# never in a unity batch (its flag must not reach other files); chosen at run time by the CPU.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(afsmc_control PRIVATE sum_of_sines_avx.cpp)
  set_source_files_properties(sum_of_sines_avx.cpp PROPERTIES COMPILE_OPTIONS -mavx SKIP_UNITY_BUILD_INCLUSION ON)
  target_compile_definitions(afsmc_control PRIVATE AFSMC_SUM_OF_SINES_AVX)
endif()

# The laws beyond the paper's families (control/law.hpp), one line each.
afsmc_register_law(control/laws/slotine_li.hpp afsmc::control::SlotineLi)
