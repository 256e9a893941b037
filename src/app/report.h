#pragma once

#include <filesystem>
#include <ostream>

#include "scenario/scenario.h"
#include "sim/compare.h"
#include "sim/run.h"

namespace tandem::app {

// The short table `tandem run` prints when it ends.
void PrintRunReport(std::ostream& out, const sim::RunSummary& summary, const std::filesystem::path& out_dir);

// One "tandem: warning:" line per kind of trouble in the run's health
// block, `prefix` before each (a compare's method); nothing for a clean run.
// Printed under --quiet too: a campaign's log shows them.
void PrintHealthWarnings(std::ostream& out, const sim::RunSummary& summary, const std::string& prefix);

// The results table of `tandem compare`: per vehicle and total for every
// method, with the paper's rows beside them for the paper's scenario.
void PrintComparison(std::ostream& out, const Scenario& scenario, const std::vector<sim::RunSummary>& results,
                     const std::filesystem::path& out_dir, const std::string& plant);

// The sensitivity table of `tandem compare --sweep-weights`.
void PrintSweep(std::ostream& out, const Scenario& scenario, const std::vector<sim::SweepCell>& cells,
                const std::filesystem::path& out_dir);

}  // namespace tandem::app
