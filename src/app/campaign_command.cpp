#include "app/campaign_command.h"

#include <iostream>
#include <thread>

#include "app/commands.h"
#include "campaign/campaign_file.h"
#include "campaign/engine.h"
#include "campaign/mpi_pool.h"
#include "campaign/report.h"
#include "core/errors.h"
#include "render/campaign_plots.h"
#include "render/html_report.h"
#include "sim/process/interrupt.h"

namespace tandem::app {
namespace {

std::filesystem::path OutDirOf(const CampaignFlags& flags, const campaign::Campaign& campaign) {
  return flags.out_dir.empty() ? std::filesystem::path("out") / "campaigns" / campaign.name
                               : std::filesystem::path(flags.out_dir);
}

int DefaultJobs() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

void PrintTally(const campaign::Campaign& campaign, const campaign::CampaignTally& tally,
                const std::filesystem::path& out_dir) {
  std::cout << "campaign " << campaign.name << ": " << tally.total << " runs";
  if (tally.recorded_before > 0) std::cout << " (" << tally.recorded_before << " recorded before)";
  std::cout << "; this time " << tally.ok << " ok, " << tally.failed << " failed, " << tally.crashed << " crashed";
  if (tally.not_run > 0) std::cout << ", " << tally.not_run << " not run (continue with --resume)";
  std::cout << ", " << tally.wall_s << " s\n"
            << "database: " << campaign::DatabaseFile(out_dir).string() << " (table runs)\n";
}

// The rank that keeps the database: checks every variant, then runs.
int RunAsCoordinator(const CampaignFlags& flags, const campaign::MpiSession* session) {
  campaign::Campaign campaign;
  try {
    campaign = campaign::LoadCampaign(flags.file);
    campaign::ValidateVariants(campaign, campaign::ExpandVariants(campaign));
  } catch (const InputError&) {
    if (session) session->AgreeToStart(false);
    throw;
  }
  if (session && !session->AgreeToStart(true)) return kExitInput;
  campaign::CampaignOptions options;
  options.out_dir = OutDirOf(flags, campaign);
  options.jobs = flags.jobs.value_or(session ? 1 : DefaultJobs());
  options.resume = flags.resume;
  options.force = flags.force;
  options.show_progress = !flags.quiet;
  std::optional<campaign::MpiWorkerPool> pool;
  if (session && session->size() > 1) pool.emplace(*session);
  const campaign::CampaignTally tally = campaign::RunCampaign(campaign, options, pool ? &*pool : nullptr);
  if (!flags.quiet) PrintTally(campaign, tally, options.out_dir);
  if (tally.interrupted_by) {
    std::cerr << "tandem: campaign stopped by " << sim::SignalName(*tally.interrupted_by)
              << "; every finished run is recorded\n";
    return 128 + *tally.interrupted_by;
  }
  return CampaignReportCommand(options.out_dir.string(), flags.quiet, flags.figure_formats);
}

}  // namespace

int CampaignCommand(const CampaignFlags& flags) {
  sim::InstallInterruptHandlers();
  if (!campaign::LaunchedByMpi()) return RunAsCoordinator(flags, nullptr);
  const campaign::MpiSession session;
  if (session.rank() == 0) return RunAsCoordinator(flags, &session);
  // Another rank: the same campaign file, read here too; rank 0 says go.
  std::optional<campaign::Campaign> campaign;
  try {
    campaign = campaign::LoadCampaign(flags.file);
  } catch (const InputError&) {
    campaign.reset();
  }
  if (!session.AgreeToStart(false) || !campaign) return kExitInput;
  campaign::ServeAsWorker(*campaign, OutDirOf(flags, *campaign));
  return kExitOk;
}

int CampaignReportCommand(const std::string& dir, bool quiet, const std::string& figure_formats,
                          const std::string& by) {
  const campaign::CampaignReport report = campaign::BuildReport(dir);
  const std::optional<campaign::CampaignReport> pooled =
      by.empty() ? std::nullopt : std::optional(campaign::BuildReport(dir, by));
  const std::filesystem::path out_dir(dir);
  campaign::WriteReportCsv(out_dir / "report.csv", report);
  if (pooled) campaign::WriteReportCsv(out_dir / "report_by.csv", *pooled);
  campaign::WriteRunsCsv(out_dir, out_dir / "runs.csv");
  sim::RestoreDefaultInterruptHandlers();  // drawing has no run to finish: Ctrl-C ends it
  const auto plots = render::DrawCampaignPlots(out_dir, *render::ParseFigureFormats(figure_formats));  // CLI11 checked
  render::WriteHtmlReport(out_dir);
  if (quiet) return kExitOk;
  campaign::PrintReport(std::cout, pooled ? *pooled : report);
  std::cout << "\nreport: " << (out_dir / (pooled ? "report_by.csv" : "report.csv")).string()
            << ", runs: " << (out_dir / "runs.csv").string() << "; " << plots.size() << " plots in "
            << (out_dir / "plots").string() << "; the page: " << (out_dir / "index.html").string() << "\n";
  return kExitOk;
}

}  // namespace tandem::app
