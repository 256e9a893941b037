# Process plumbing: the simulation child, signals, run folders, the thread
# pool, local ports, the progress bar and captured console lines.
add_library(tandem_sim_process
  child_process.cpp
  interrupt.cpp
  local_port.cpp
  progress.cpp
  run_folder.cpp
  stream_lines.cpp
  thread_pool.cpp)
tandem_expose_headers(tandem_sim_process)
target_link_libraries(tandem_sim_process PUBLIC tandem_core PRIVATE tandem_warnings Threads::Threads)
