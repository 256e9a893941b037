#pragma once

#include <filesystem>
#include <ostream>

#include "sim/run.h"

namespace tandem::app {

// The short table `tandem run` prints when it ends.
void PrintRunReport(std::ostream& out, const sim::RunSummary& summary, const std::filesystem::path& out_dir);

}  // namespace tandem::app
