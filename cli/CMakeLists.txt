# The strict parsing of option values, in a library of its own so that the tests check it directly.
add_library(afsmc_cli_parse STATIC parse_vector.cpp)
target_link_libraries(afsmc_cli_parse PUBLIC afsmc_common)
target_link_libraries(afsmc_lib_all INTERFACE afsmc_cli_parse)

add_executable(afsmc main.cpp cmd_report.cpp cmd_gate.cpp cmd_baseline.cpp cmd_model.cpp cmd_config.cpp cmd_simulate.cpp cmd_prove.cpp cmd_check.cpp cmd_sensitivity.cpp cmd_tune.cpp
               cmd_merge.cpp cmd_reach.cpp cmd_check_certificate.cpp cmd_eval.cpp cmd_margins.cpp cmd_enclose.cpp continue_round.cpp common_options.cpp campaign_steps.cpp)
target_link_libraries(afsmc PRIVATE afsmc_lib_all CLI11::CLI11)
# CLI11 2.1 is header-only and costs ~9 s of compilation per translation unit that includes it: the
# subcommands are compiled in two unity batches (one per core) instead of twelve times.
set_target_properties(afsmc PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
