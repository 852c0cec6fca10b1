# Property-based suite (issue 6): generators and properties shared by tests and `afsmc check`.
add_library(afsmc_properties INTERFACE)
target_link_libraries(afsmc_properties INTERFACE afsmc_control rapidcheck)
