# Each library exposes only its own headers. A library's include root is a
# folder in the build tree that holds one link, named after the library's
# source folder (network -> src/network), so that `#include "network/rpnc.h"`
# resolves for whoever links tandem_network and fails for everyone else.
# The build enforces docs/architecture.md's one-way dependencies this way;
# tests/layering proves it.
function(tandem_expose_headers target)
  get_filename_component(folder "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  set(root "${PROJECT_BINARY_DIR}/include/${target}")
  file(MAKE_DIRECTORY "${root}")
  if(NOT EXISTS "${root}/${folder}")
    file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${root}/${folder}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC "${root}")
endfunction()
