# The interfaces the loop is made of: the plant, the controllers, the
# network, and the member list they share.
add_library(tandem_sim_parts platoon_members.cpp reference_signal.cpp)
tandem_expose_headers(tandem_sim_parts)
target_link_libraries(tandem_sim_parts
  PUBLIC tandem_core tandem_scenario tandem_control nlohmann_json::nlohmann_json
  PRIVATE tandem_warnings)
