add_executable(afsmc main.cpp parse_vector.cpp cmd_model.cpp cmd_config.cpp)
target_link_libraries(afsmc PRIVATE afsmc_lib_all CLI11::CLI11)
