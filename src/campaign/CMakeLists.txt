# Campaigns: many runs of one scenario, each its own `tandem run` process,
# on local workers or MPI ranks, recorded in SQLite (docs/campaigns.md).
add_library(tandem_campaign
  campaign_file.cpp
  engine.cpp
  mpi_pool.cpp
  report.cpp
  results_db.cpp
  run_process.cpp
  run_table.cpp)
tandem_expose_headers(tandem_campaign)
target_link_libraries(tandem_campaign
  PUBLIC tandem_core tandem_scenario tandem_sim
  PRIVATE tandem_warnings tandem_control SQLite::SQLite3 MPI::MPI_CXX nlohmann_json::nlohmann_json)
