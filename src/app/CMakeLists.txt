add_library(tandem_app report.cpp)
tandem_expose_headers(tandem_app)
target_link_libraries(tandem_app
  PUBLIC tandem_sim
  PRIVATE tandem_warnings)

add_executable(tandem main.cpp)
target_link_libraries(tandem PRIVATE tandem_app tandem_scenario tandem_render tandem_warnings CLI11::CLI11)
# The executable is build/tandem.
set_target_properties(tandem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
