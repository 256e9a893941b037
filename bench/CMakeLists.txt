# Benchmarks print figures and assert nothing about time. Results of record
# go into docs/benchmarks.md with the machine and the command.
add_executable(tandem_bench_cosim cosim_bench.cpp)
target_link_libraries(tandem_bench_cosim PRIVATE
  tandem_scenario tandem_sim tandem_warnings benchmark::benchmark nlohmann_json::nlohmann_json)
target_compile_definitions(tandem_bench_cosim PRIVATE
  TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TANDEM_EXECUTABLE="$<TARGET_FILE:tandem>")
add_dependencies(tandem_bench_cosim tandem)

add_executable(tandem_bench_corridor corridor_bench.cpp)
target_link_libraries(tandem_bench_corridor PRIVATE tandem_scenario tandem_sim tandem_warnings benchmark::benchmark)
target_compile_definitions(tandem_bench_corridor PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Not a benchmark: the corridor bench's scaling figure, from its JSON.
add_executable(tandem_plot_corridor_scaling plot_scaling.cpp)
target_link_libraries(tandem_plot_corridor_scaling PRIVATE tandem_render tandem_warnings nlohmann_json::nlohmann_json)

add_executable(tandem_bench_rpnc rpnc_bench.cpp)
target_link_libraries(tandem_bench_rpnc PRIVATE tandem_network tandem_warnings benchmark::benchmark)

add_executable(tandem_bench_dmpc dmpc_bench.cpp)
target_link_libraries(tandem_bench_dmpc PRIVATE tandem_control tandem_warnings benchmark::benchmark)

# Not a benchmark: the tool that records tests/data/qp_catalogue/ from runs.
add_executable(tandem_record_qp_catalogue record_qp_catalogue.cpp)
target_link_libraries(tandem_record_qp_catalogue PRIVATE
  tandem_scenario tandem_sim tandem_control tandem_warnings nlohmann_json::nlohmann_json)
target_compile_definitions(tandem_record_qp_catalogue PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
