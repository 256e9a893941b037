# sim/ in rooms (docs/architecture.md), each a library with its own include
# root, so that the build enforces who may include whom:
#   parts <- net, platoon, sumo, record <- sim (the loop and the wiring);
#   process (core only) <- platoon, sumo
# parts: the interfaces the loop is made of (Plant, Controllers, Network, Member);
# process: child processes, signals, run folders, threads (core only).
add_subdirectory(parts)
add_subdirectory(process)
add_subdirectory(net)
add_subdirectory(platoon)
add_subdirectory(sumo)
add_subdirectory(record)

add_library(tandem_sim
  compare.cpp
  cosim_loop.cpp
  model_plant.cpp
  network_run.cpp
  run.cpp)
tandem_expose_headers(tandem_sim)
target_link_libraries(tandem_sim
  PUBLIC tandem_sim_parts tandem_sim_process tandem_sim_net tandem_sim_platoon tandem_sim_sumo tandem_sim_record
  PRIVATE tandem_warnings)
