# The version is written at every build from `git describe`.
set(TANDEM_VERSION_FILE ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(tandem_version_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${TANDEM_VERSION_FILE}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/TandemVersionFile.cmake
  BYPRODUCTS ${TANDEM_VERSION_FILE}
  COMMENT "Tandem version from git describe")

add_library(tandem_core
  atomic_file.cpp
  csv_writer.cpp
  markup.cpp
  number_format.cpp
  stats.cpp
  ${TANDEM_VERSION_FILE})
add_dependencies(tandem_core tandem_version_file)
tandem_expose_headers(tandem_core)
target_link_libraries(tandem_core PRIVATE tandem_warnings)
