#include "campaign/mpi_pool.h"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "core/errors.h"

// Every call goes through MPI's profiling names (PMPI_*), which the MPI
// standard defines alongside MPI_*: Ipopt's sequential MUMPS, linked into
// the same executable ahead of libmpi, exports single-process MPI_Init,
// MPI_Send ... of its own (MUMPS's libmpiseq), and a plain MPI_Init would
// bind to those instead of OpenMPI's.
namespace tandem::campaign {
namespace {

enum Tag : int { kAsk = 1, kResult = 2, kWork = 3, kStop = 4 };

std::string Serialise(int index, const RunOutcome& outcome) {
  const nlohmann::json json = {{"index", index},
                               {"status", RunStatusName(outcome.status)},
                               {"reason", outcome.reason},
                               {"exit_code", outcome.exit_code},
                               {"summary", outcome.summary_json},
                               {"wall_s", outcome.wall_s},
                               {"host", outcome.host}};
  return json.dump();
}

std::pair<int, RunOutcome> Deserialise(const std::string& text) {
  const nlohmann::json json = nlohmann::json::parse(text);
  RunOutcome outcome;
  const std::optional<RunStatus> status = ParseRunStatus(json.at("status").get<std::string>());
  if (!status) throw std::runtime_error("MPI worker sent an unknown run status: " + json.at("status").dump());
  outcome.status = *status;
  outcome.reason = json.at("reason");
  outcome.exit_code = json.at("exit_code");
  outcome.summary_json = json.at("summary");
  outcome.wall_s = json.at("wall_s");
  outcome.host = json.at("host");
  return {json.at("index").get<int>(), outcome};
}

}  // namespace

bool LaunchedByMpi() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(variable) != nullptr) return true;
  }
  return false;
}

MpiSession::MpiSession() {
  if (PMPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw RuntimeFailure("MPI_Init failed");
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  PMPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { PMPI_Finalize(); }

bool MpiSession::AgreeToStart(bool start) const {
  int go = start ? 1 : 0;
  PMPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return go == 1;
}

MpiWorkerPool::MpiWorkerPool(const MpiSession& session) : size_(session.size()) {}

std::vector<std::pair<int, RunOutcome>> MpiWorkerPool::Pump() {
  std::vector<std::pair<int, RunOutcome>> results;
  while (true) {
    int waiting = 0;
    MPI_Status status;
    PMPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
    if (!waiting) break;
    int length = 0;
    PMPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    PMPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kResult) {
      results.push_back(Deserialise(text));
      busy_.erase(status.MPI_SOURCE);
    }
    idle_.push_back(status.MPI_SOURCE);  // a result is also the next ask
  }
  return results;
}

std::optional<int> MpiWorkerPool::TakeIdle() {
  if (idle_.empty()) return std::nullopt;
  const int worker = idle_.front();
  idle_.pop_front();
  return worker;
}

void MpiWorkerPool::Assign(int worker, int run_index) {
  PMPI_Send(&run_index, 1, MPI_INT, worker, kWork, MPI_COMM_WORLD);
  busy_.insert(worker);
}

void MpiWorkerPool::StopAll() {
  // Every worker asks once more after its last result: wait for all of them.
  std::set<int> stopped;
  for (int worker : idle_) stopped.insert(worker);
  idle_.clear();
  while (static_cast<int>(stopped.size()) < size_ - 1) {
    Pump();
    for (int worker : idle_) stopped.insert(worker);
    idle_.clear();
  }
  int none = 0;
  for (int worker = 1; worker < size_; ++worker) PMPI_Send(&none, 1, MPI_INT, worker, kStop, MPI_COMM_WORLD);
}

void ServeAsWorker(const Campaign& campaign, const std::filesystem::path& out_dir) {
  const std::vector<Variant> variants = ExpandVariants(campaign);
  const std::vector<RunSpec> runs = ExpandRuns(campaign, variants);
  const std::filesystem::path executable = SelfExecutable();
  char nothing = 0;
  PMPI_Send(&nothing, 0, MPI_CHAR, 0, kAsk, MPI_COMM_WORLD);
  while (true) {
    int index = 0;
    MPI_Status status;
    PMPI_Recv(&index, 1, MPI_INT, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) return;
    const RunSpec& run = runs.at(static_cast<std::size_t>(index));
    const auto args =
        RunArguments(campaign, variants.at(static_cast<std::size_t>(run.variant)), run, RunDir(out_dir, run));
    const RunOutcome outcome = RunToEnd(executable, args, RunDir(out_dir, run), LogFile(out_dir, run));
    const std::string text = Serialise(index, outcome);
    PMPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
  }
}

}  // namespace tandem::campaign
