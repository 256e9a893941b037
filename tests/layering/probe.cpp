// A translation unit that only includes one header, compiled against one
// library's usage requirements (tests/layering/CMakeLists.txt): it builds
// when the library may see that header, and fails when the layering
// forbids it.
#include TANDEM_PROBE_HEADER

int tandem_layering_probe() { return 0; }
