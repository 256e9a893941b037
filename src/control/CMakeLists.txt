# The control realm (docs/method.md 2). Depends on core alone; the solvers
# stay in the .cpp files of qp/.
add_library(tandem_control
  delay_policy.cpp
  dmpc.cpp
  follower_qp.cpp
  mailbox.cpp
  method.cpp
  path_cacc.cpp
  ploeg_cacc.cpp
  safety_brake.cpp
  traffic_cap.cpp
  qp/clp_qp_solver.cpp
  qp/abs_presolve.cpp
  qp/dense_qp_solver.cpp
  qp/gi_factors.cpp
  qp/goldfarb_idnani.cpp
  qp/ipopt_qp_solver.cpp
  qp/qp_problem.cpp
  qp/qp_solver.cpp)
tandem_expose_headers(tandem_control)
target_link_libraries(tandem_control
  PUBLIC tandem_core Eigen3::Eigen
  PRIVATE tandem_warnings PkgConfig::CLP PkgConfig::IPOPT)
