# Recording: steps.csv, timing.csv, the metrics, summary.json's one schema,
# provenance. It knows the network only through sim/parts/network.h.
add_library(tandem_sim_record metrics.cpp provenance.cpp recorder.cpp run_health.cpp run_summary.cpp step_files.cpp)
tandem_expose_headers(tandem_sim_record)
target_link_libraries(tandem_sim_record
  PUBLIC tandem_sim_parts tandem_core tandem_scenario tandem_control
  PRIVATE tandem_warnings)
