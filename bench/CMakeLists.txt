# Benchmarks print figures and assert nothing about time. Results of record
# go into docs/benchmarks.md with the machine and the command.
add_executable(tandem_bench_cosim cosim_bench.cpp)
target_link_libraries(tandem_bench_cosim PRIVATE tandem_scenario tandem_sim tandem_warnings benchmark::benchmark)
target_compile_definitions(tandem_bench_cosim PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tandem_bench_rpnc rpnc_bench.cpp)
target_link_libraries(tandem_bench_rpnc PRIVATE tandem_network tandem_warnings benchmark::benchmark)

add_executable(tandem_bench_dmpc dmpc_bench.cpp)
target_link_libraries(tandem_bench_dmpc PRIVATE tandem_control tandem_warnings benchmark::benchmark)
