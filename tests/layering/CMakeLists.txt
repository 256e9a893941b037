# The layering of docs/architecture.md, proved by the build: each probe
# compiles one include against one library. A forbidden include must fail
# with "No such file" for exactly that header; an allowed one must build,
# so that the forbidden probes cannot pass for another reason.
set(TANDEM_PROBES
  # library        header                 expectation
  "tandem_network  sim/run.h              forbidden"
  "tandem_network  control/dmpc.h         forbidden"
  "tandem_network  render/render.h        forbidden"
  "tandem_control  network/rpnc.h         forbidden"
  "tandem_control  sim/dmpc_platoon.h     forbidden"
  "tandem_core     network/rpnc.h         forbidden"
  "tandem_scenario sim/run.h              forbidden"
  "tandem_render   sim/run_summary.h      forbidden"
  "tandem_sim      app/report.h           forbidden"
  "tandem_sim      campaign/engine.h      forbidden"
  "tandem_render   campaign/report.h      forbidden"
  "tandem_network  core/message.h         allowed"
  "tandem_control  core/message.h         allowed"
  "tandem_sim      network/rpnc.h         allowed"
  "tandem_sim      control/dmpc.h         allowed"
  "tandem_campaign sim/interrupt.h        allowed")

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
