include(GoogleTest)

# Unit tests: no SUMO process, fast.
add_executable(tandem_unit_tests
  core/rng_test.cpp
  core/number_format_test.cpp
  core/csv_writer_test.cpp
  core/stats_test.cpp
  scenario/scenario_loader_test.cpp
  scenario/scenario_network_check_test.cpp
  scenario/scenario_override_test.cpp
  scenario/scenario_writer_test.cpp
  control/path_cacc_test.cpp
  control/abs_presolve_test.cpp
  control/gi_factors_test.cpp
  control/qp_solver_test.cpp
  control/qp_catalogue_test.cpp
  control/dmpc_test.cpp
  control/traffic_cap_test.cpp
  control/safety_brake_test.cpp
  control/delay_policy_test.cpp
  network/reliability_test.cpp
  network/path_arrival_test.cpp
  network/rpnc_test.cpp
  network/corridor_test.cpp
  network/retire_test.cpp
  network/milp_test.cpp
  sim/metrics_test.cpp
  sim/reference_signal_test.cpp
  sim/dmpc_platoon_test.cpp
  sim/codesign_test.cpp
  sim/threads_test.cpp
  sim/defaults_test.cpp
  campaign/campaign_file_test.cpp
  campaign/results_db_test.cpp)
target_link_libraries(tandem_unit_tests PRIVATE
  tandem_core tandem_scenario tandem_control tandem_network tandem_sim tandem_campaign tandem_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(tandem_unit_tests PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(tandem_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(tandem_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Integration tests: they start SUMO (libsumo in process, or a sumo server
# for TraCI), or run the tandem executable.
add_executable(tandem_integration_tests
  sim/sumo_kinematics_test.cpp
  sim/run_test.cpp
  sim/cosim_test.cpp
  sim/cc_peer_test.cpp
  sim/baselines_test.cpp
  sim/safety_test.cpp
  sim/string_test.cpp
  sim/corridor_run_test.cpp
  sim/method_table_test.cpp
  app/cli_test.cpp
  app/reliability_test.cpp
  app/user_files_test.cpp
  app/waits_test.cpp
  app/fuzz_test.cpp
  app/user_world_test.cpp
  app/health_test.cpp
  app/report_test.cpp
  campaign/campaign_test.cpp)
target_link_libraries(tandem_integration_tests PRIVATE
  tandem_core tandem_scenario tandem_sim tandem_campaign tandem_render tandem_warnings GTest::gtest_main nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(tandem_integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tandem_integration_tests PRIVATE
  TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TANDEM_EXECUTABLE="$<TARGET_FILE:tandem>"
  SUMO_BINARY="${SUMO_BINARY}"
  MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")
add_dependencies(tandem_integration_tests tandem)
gtest_discover_tests(tandem_integration_tests PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# Rendering a committed fixture run folder (no SUMO).
add_executable(tandem_render_tests render/render_test.cpp)
target_link_libraries(tandem_render_tests PRIVATE tandem_render tandem_warnings GTest::gtest_main)
target_include_directories(tandem_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tandem_render_tests PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tandem_render_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
add_subdirectory(layering)

# docs/tutorial.md, block by block, as a user would type it.
add_test(NAME Tutorial.RunsAsWritten
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorial/run_tutorial.sh ${PROJECT_SOURCE_DIR}/docs/tutorial.md
          $<TARGET_FILE_DIR:tandem>)
set_tests_properties(Tutorial.RunsAsWritten PROPERTIES LABELS integration TIMEOUT 600)

# python/tandem_results on outputs Tandem writes, with Debian's python3
# (python3-pandas, python3-pytest): another python3 first on the PATH may lack them.
find_program(TANDEM_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME Python.TandemResultsLoadRunsComparesAndCampaigns
  COMMAND ${TANDEM_DEBIAN_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(Python.TandemResultsLoadRunsComparesAndCampaigns PROPERTIES LABELS integration TIMEOUT 600
  ENVIRONMENT "TANDEM_EXE=$<TARGET_FILE:tandem>;TANDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONPATH=${PROJECT_SOURCE_DIR}/python")

# README.md's commands, as written, after `make demo`, in a fresh copy of the tree.
add_test(NAME Readme.EveryCommandRunsAfterMakeDemo
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme/run_readme.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(Readme.EveryCommandRunsAfterMakeDemo PROPERTIES LABELS integration TIMEOUT 900)

# The tree follows .clang-format (docs/architecture.md).
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME Format.TreeFollowsClangFormat
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Format.TreeFollowsClangFormat PROPERTIES LABELS unit ENVIRONMENT "CLANG_FORMAT=${CLANG_FORMAT}")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Format.NoFileOver500LinesNoFunctionOver80
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/format/check_sizes.py ${PROJECT_SOURCE_DIR})
set_tests_properties(Format.NoFileOver500LinesNoFunctionOver80 PROPERTIES LABELS unit)
