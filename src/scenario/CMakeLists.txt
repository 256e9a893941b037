add_library(tandem_scenario
  cells_section.cpp
  control_section.cpp
  scenario_loader.cpp
  sumo_net.cpp
  scenario_writer.cpp
  starter_scenario.cpp
  sumo_config_file.cpp
  sumo_section.cpp
  xml_tags.cpp
  yaml_fields.cpp)
tandem_expose_headers(tandem_scenario)
target_link_libraries(tandem_scenario
  PUBLIC tandem_core
  PRIVATE tandem_warnings yaml-cpp::yaml-cpp)
