add_executable(afsmc main.cpp cmd_report.cpp cmd_gate.cpp cmd_baseline.cpp parse_vector.cpp cmd_model.cpp cmd_config.cpp cmd_simulate.cpp cmd_prove.cpp cmd_check.cpp)
target_link_libraries(afsmc PRIVATE afsmc_lib_all CLI11::CLI11)
