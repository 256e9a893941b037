add_library(tandem_core
  csv_writer.cpp
  number_format.cpp
  stats.cpp)
tandem_expose_headers(tandem_core)
target_link_libraries(tandem_core PRIVATE tandem_warnings)
