# The communication realm (method.md 1). Depends on core alone.
add_library(tandem_network
  dtmc.cpp
  reliability.cpp
  time_graph.cpp)
target_link_libraries(tandem_network
  PUBLIC tandem_core Eigen3::Eigen
  PRIVATE tandem_warnings)
