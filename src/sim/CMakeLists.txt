add_library(tandem_sim
  libsumo_backend.cpp
  libtraci_backend.cpp
  metrics.cpp
  progress.cpp
  reference_signal.cpp
  run.cpp
  run_outputs.cpp
  sumo_session.cpp)
target_link_libraries(tandem_sim
  PUBLIC tandem_core tandem_scenario
  PRIVATE tandem_warnings tandem_control Sumo::libsumo Sumo::libtraci nlohmann_json::nlohmann_json)
