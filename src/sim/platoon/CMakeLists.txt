# The platoons' controller adapters: the DMPC, the CACCs, cruise.
add_library(tandem_sim_platoon cacc_platoon.cpp dmpc_platoon.cpp platoon_mail.cpp traffic_rules.cpp)
tandem_expose_headers(tandem_sim_platoon)
target_link_libraries(tandem_sim_platoon
  PUBLIC tandem_sim_parts tandem_sim_process tandem_control
  PRIVATE tandem_warnings)
