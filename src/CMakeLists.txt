# Dependencies run one way: core <- control, network, scenario <- sim <- campaign <- app.
add_subdirectory(core)
add_subdirectory(control)
add_subdirectory(network)
add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(campaign)
add_subdirectory(app)
