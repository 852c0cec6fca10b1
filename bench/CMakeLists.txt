# Google Benchmark targets (performance is measured here, never in timed unit tests).
add_executable(bench_simulation bench_simulation.cpp)
target_link_libraries(bench_simulation PRIVATE afsmc_sim afsmc_study benchmark::benchmark)
add_executable(bench_certify bench_certify.cpp)
target_link_libraries(bench_certify PRIVATE afsmc_certify afsmc_study benchmark::benchmark)
add_executable(bench_properties bench_properties.cpp)
target_link_libraries(bench_properties PRIVATE afsmc_properties afsmc_study benchmark::benchmark)
add_executable(bench_proofs bench_proofs.cpp)
target_link_libraries(bench_proofs PRIVATE afsmc_proofs afsmc_study benchmark::benchmark)
