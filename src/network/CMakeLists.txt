# The communication realm (method.md 1). Depends on core alone.
add_library(tandem_network
  cbc_solver.cpp
  channel.cpp
  dtmc.cpp
  milp.cpp
  reliability.cpp
  rpnc.cpp
  time_graph.cpp
  topology.cpp)
target_link_libraries(tandem_network
  PUBLIC tandem_core Eigen3::Eigen
  PRIVATE tandem_warnings PkgConfig::CBC PkgConfig::CLP)
