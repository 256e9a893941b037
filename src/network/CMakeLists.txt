# The communication realm (docs/method.md 1). Depends on core alone.
add_library(tandem_network
  cbc_solver.cpp
  channel.cpp
  dtmc.cpp
  milp.cpp
  milp_blocks.cpp
  path_arrival.cpp
  publish.cpp
  reliability.cpp
  rpnc.cpp
  rpnc_state.cpp
  schedule_apply.cpp
  schedule_milp.cpp
  schedule_plan.cpp
  serving_cells.cpp
  topology.cpp
  traffic.cpp)
tandem_expose_headers(tandem_network)
target_link_libraries(tandem_network
  PUBLIC tandem_core Eigen3::Eigen
  PRIVATE tandem_warnings PkgConfig::CBC PkgConfig::CLP)
