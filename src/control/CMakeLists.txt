add_library(tandem_control
  path_cacc.cpp)
target_link_libraries(tandem_control
  PUBLIC tandem_core
  PRIVATE tandem_warnings)
