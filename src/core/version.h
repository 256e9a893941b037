#pragma once

namespace tandem {

// "0.1.0+<git describe>" of the tree Tandem was built from (cmake/TandemVersionFile.cmake).
const char* TandemVersion();

}  // namespace tandem
