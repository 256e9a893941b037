#pragma once

#include <string>
#include <vector>

#include "campaign/campaign_file.h"
#include "campaign/results_db.h"
#include "campaign/run_process.h"

// What the campaign database holds, and how a run's outcome becomes its
// row in `runs` (columns: docs/campaigns.md).
namespace tandem::campaign {

struct CampaignTables {
  std::vector<std::string> run_columns;
  std::vector<std::string> vehicle_ids;  // the scenario's, for the cost_<id> columns
};

// The files a campaign's runs read: the scenario, and the SUMO network,
// additional and route files of every variant.
std::vector<std::filesystem::path> InputFiles(const Campaign& campaign, const std::vector<Variant>& variants);
// A hash of those files' names and texts: checked before each run starts
// and as each ends, so that a file changed mid-campaign cannot mix results.
std::string InputsFingerprint(const std::vector<std::filesystem::path>& files);
// A fingerprint of what the campaign runs: the campaign file, its inputs and
// the run list. --resume refuses a folder whose fingerprint differs.
std::string Fingerprint(const Campaign& campaign, const std::string& inputs, const std::vector<RunSpec>& runs);

// Creates the tables of a new database, or checks that an existing one
// belongs to this campaign (InputError otherwise).
CampaignTables PrepareTables(ResultsDb& db, const Campaign& campaign, const std::vector<Variant>& variants,
                             const std::vector<RunSpec>& runs, const std::string& inputs);

std::set<std::string> RecordedRunIds(ResultsDb& db);
// Removes the rows of runs that failed for a reason outside the run (a lock
// of a killed process, a missing file) so that --resume runs them again;
// returns their ids.
std::vector<std::string> ForgetRunsFailedFromOutside(ResultsDb& db);

// The database's layout version, in the `campaign` table's `schema_version`
// (docs/campaigns.md): 2 added the long tables `run_params` and
// `vehicle_costs`. Readers check it.
inline constexpr int kSchemaVersion = 2;

// A run's rows of the long tables: one per grid value (run_id, path,
// value) and one per vehicle (run_id, vehicle, role, total_cost,
// state_cost), so that campaigns over different grids and scenarios stack.
struct LongRows {
  std::vector<Row> params;
  std::vector<Row> vehicle_costs;
};
LongRows RunLongRows(const Variant& variant, const RunSpec& run, const RunOutcome& outcome);
// Writes a run's row of `runs` and its long rows in one transaction.
void InsertRun(ResultsDb& db, const CampaignTables& tables, const Variant& variant, const RunSpec& run,
               const RunOutcome& outcome, const std::string& run_dir);

// The run's row, in `tables.run_columns` order. `run_dir` is relative to
// the campaign folder, so rows do not depend on where it lies.
Row RunRow(const CampaignTables& tables, const Variant& variant, const RunSpec& run, const RunOutcome& outcome,
           const std::string& run_dir);

}  // namespace tandem::campaign
