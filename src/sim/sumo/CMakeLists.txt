# SUMO: the session over libsumo or libtraci (the only code that touches
# either), the plant on it, sumo-gui, run.sumocfg.
add_library(tandem_sim_sumo
  libsumo_backend.cpp
  libtraci_backend.cpp
  sumo_config.cpp
  sumo_gui.cpp
  sumo_plant.cpp
  sumo_session.cpp
  traci_relay.cpp
  traci_watchdog.cpp)
tandem_expose_headers(tandem_sim_sumo)
target_link_libraries(tandem_sim_sumo
  PUBLIC tandem_sim_parts tandem_sim_process
  PRIVATE tandem_warnings Sumo::libsumo Sumo::libtraci)
