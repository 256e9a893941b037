add_library(tandem_sim
  cacc_platoon.cpp
  child_process.cpp
  compare.cpp
  cosim_loop.cpp
  dmpc_platoon.cpp
  interrupt.cpp
  libsumo_backend.cpp
  libtraci_backend.cpp
  metrics.cpp
  model_plant.cpp
  network_outputs.cpp
  network_run.cpp
  network_setup.cpp
  platoon_members.cpp
  progress.cpp
  recorder.cpp
  reference_signal.cpp
  run.cpp
  run_folder.cpp
  run_summary.cpp
  step_files.cpp
  sumo_plant.cpp
  sumo_session.cpp)
tandem_expose_headers(tandem_sim)
target_link_libraries(tandem_sim
  PUBLIC tandem_core tandem_scenario tandem_network tandem_control nlohmann_json::nlohmann_json
  PRIVATE tandem_warnings Sumo::libsumo Sumo::libtraci)
