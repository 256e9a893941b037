add_library(tandem_sim
  libsumo_backend.cpp
  libtraci_backend.cpp
  compare.cpp
  dmpc_platoon.cpp
  metrics.cpp
  model_plant.cpp
  network_outputs.cpp
  network_run.cpp
  network_setup.cpp
  progress.cpp
  reference_signal.cpp
  run.cpp
  run_outputs.cpp
  sumo_session.cpp)
target_link_libraries(tandem_sim
  PUBLIC tandem_core tandem_scenario tandem_network tandem_control nlohmann_json::nlohmann_json
  PRIVATE tandem_warnings Sumo::libsumo Sumo::libtraci)
