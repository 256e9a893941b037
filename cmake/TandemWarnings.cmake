# Project code compiles with warnings on and warnings as errors. Third-party
# headers come in as SYSTEM includes through their imported targets, so their
# warnings do not stop the build.
add_library(tandem_warnings INTERFACE)
target_compile_options(tandem_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Werror)
