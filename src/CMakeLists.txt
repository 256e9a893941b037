# Dependencies run one way: core <- control, scenario <- sim <- app.
add_subdirectory(core)
add_subdirectory(control)
add_subdirectory(scenario)
add_subdirectory(sim)
add_subdirectory(app)
