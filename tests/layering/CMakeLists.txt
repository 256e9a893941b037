# The layering of docs/architecture.md, proved by the build: each probe
# compiles one include against one library. A forbidden include must fail
# with "No such file" for exactly that header; an allowed one must build,
# so that the forbidden probes cannot pass for another reason.
set(TANDEM_PROBES
  # library           header                         expectation
  "tandem_network     sim/run.h                      forbidden"
  "tandem_network     control/dmpc.h                 forbidden"
  "tandem_network     render/render.h                forbidden"
  "tandem_control     network/rpnc.h                 forbidden"
  "tandem_control     sim/platoon/dmpc_platoon.h     forbidden"
  "tandem_core        network/rpnc.h                 forbidden"
  "tandem_scenario    sim/run.h                      forbidden"
  "tandem_render      sim/record/run_summary.h       forbidden"
  "tandem_sim         app/report.h                   forbidden"
  "tandem_sim         campaign/engine.h              forbidden"
  "tandem_render      campaign/report.h              forbidden"
  # sim/'s rooms (docs/architecture.md): parts <- net, platoon,
  # sumo, record <- the loop. The recorder knows the network only by its
  # interface, the controllers never see R-PNC, SUMO stays in sim/sumo.
  "tandem_sim_parts   sim/record/recorder.h          forbidden"
  "tandem_sim_parts   sim/cosim_loop.h               forbidden"
  "tandem_sim_process scenario/scenario.h            forbidden"
  "tandem_sim_record  sim/sumo/sumo_session.h        forbidden"
  "tandem_sim_record  sim/net/rpnc_cell.h            forbidden"
  "tandem_sim_record  network/rpnc.h                 forbidden"
  "tandem_sim_platoon network/rpnc.h                 forbidden"
  "tandem_sim_platoon sim/sumo/sumo_plant.h          forbidden"
  "tandem_sim_platoon sim/net/rpnc_cell.h            forbidden"
  "tandem_sim_sumo    sim/platoon/dmpc_platoon.h     forbidden"
  "tandem_sim_sumo    sim/record/recorder.h          forbidden"
  "tandem_sim_net     sim/platoon/dmpc_platoon.h     forbidden"
  "tandem_sim_net     sim/record/recorder.h          forbidden"
  "tandem_network     core/message.h                 allowed"
  "tandem_control     core/message.h                 allowed"
  "tandem_sim         network/rpnc.h                 allowed"
  "tandem_sim         control/dmpc.h                 allowed"
  "tandem_sim         sim/sumo/sumo_plant.h          allowed"
  "tandem_sim_record  sim/parts/network.h            allowed"
  "tandem_sim_platoon sim/parts/controllers.h        allowed"
  "tandem_sim_platoon sim/process/thread_pool.h      allowed"
  "tandem_sim_net     network/rpnc.h                 allowed"
  "tandem_sim_sumo    sim/process/local_port.h       allowed"
  "tandem_campaign    sim/process/interrupt.h        allowed")

set(index 0)
foreach(probe IN LISTS TANDEM_PROBES)
  string(REGEX REPLACE " +" ";" fields "${probe}")
  list(GET fields 0 library)
  list(GET fields 1 header)
  list(GET fields 2 expectation)
  math(EXPR index "${index} + 1")
  set(target "layering_probe_${index}")
  add_library(${target} OBJECT EXCLUDE_FROM_ALL probe.cpp)
  target_link_libraries(${target} PRIVATE ${library})
  target_compile_definitions(${target} PRIVATE TANDEM_PROBE_HEADER="${header}")
  string(REPLACE "/" "_" header_name "${header}")
  set(test_name "Layering.${library}_${expectation}_${header_name}")
  add_test(NAME ${test_name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${target})
  # Probes share the build tree: one at a time.
  set_tests_properties(${test_name} PROPERTIES LABELS unit RESOURCE_LOCK tandem_build_tree)
  if(expectation STREQUAL "forbidden")
    string(REPLACE "." "\\." header_pattern "${header}")
    set_tests_properties(${test_name} PROPERTIES PASS_REGULAR_EXPRESSION "${header_pattern}: No such file or directory")
  endif()
endforeach()
