add_library(tandem_app campaign_command.cpp commands.cpp report.cpp)
tandem_expose_headers(tandem_app)
target_link_libraries(tandem_app
  PUBLIC tandem_sim tandem_campaign tandem_render
  PRIVATE tandem_warnings)

add_executable(tandem main.cpp)
target_link_libraries(tandem PRIVATE tandem_app tandem_scenario tandem_warnings CLI11::CLI11)
# The executable is build/tandem.
set_target_properties(tandem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS tandem RUNTIME DESTINATION bin)
