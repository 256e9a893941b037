# Each library exposes only its own headers. A library's include root is a
# folder in the build tree that holds one link, named after the library's
# source folder below src/ (network -> src/network, sim/record ->
# src/sim/record), so that `#include "network/rpnc.h"` resolves for whoever
# links tandem_network and fails for everyone else.
# The build enforces docs/architecture.md's one-way dependencies this way;
# tests/layering proves it.
function(tandem_expose_headers target)
  file(RELATIVE_PATH folder "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}")
  string(REGEX REPLACE "^src/" "" folder "${folder}")
  set(root "${PROJECT_BINARY_DIR}/include/${target}")
  get_filename_component(parent "${root}/${folder}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  if(NOT EXISTS "${root}/${folder}")
    file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${root}/${folder}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC "${root}")
endfunction()
