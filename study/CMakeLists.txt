# The study configuration: TOML <-> the structs of every component.
add_library(afsmc_study STATIC default_study.cpp load.cpp toml_limits.cpp toml_reader.cpp toml_writer.cpp validate.cpp validate_tuning.cpp)
target_link_libraries(afsmc_study PUBLIC afsmc_control tomlplusplus::tomlplusplus)
