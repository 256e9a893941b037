# The networks behind sim/parts/network.h: R-PNC's cell, Plexe's ideal
# network, the same-step link; and the cell's own files.
add_library(tandem_sim_net
  cell_attachments.cpp
  cell_reach.cpp
  ideal_network.cpp
  make_network.cpp
  network_outputs.cpp
  network_setup.cpp
  rpnc_cell.cpp
  same_step_link.cpp)
tandem_expose_headers(tandem_sim_net)
target_link_libraries(tandem_sim_net
  PUBLIC tandem_sim_parts tandem_network tandem_scenario
  PRIVATE tandem_warnings)
