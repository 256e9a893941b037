add_library(tandem_core
  csv_writer.cpp
  number_format.cpp
  stats.cpp)
target_include_directories(tandem_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tandem_core PRIVATE tandem_warnings)
