#pragma once

#include <deque>
#include <filesystem>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "campaign/campaign_file.h"
#include "campaign/engine.h"

// Campaigns over MPI (docs/campaigns.md): rank 0 keeps the database and
// hands out runs one at a time; every other rank asks for a run, runs it as
// a child process, sends back its outcome and asks again.
namespace tandem::campaign {

// True when this process was started by mpirun, mpiexec or srun.
bool LaunchedByMpi();

// MPI_Init for the life of the object, MPI_Finalize after.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Rank 0 says whether the campaign starts; every rank learns it.
  bool AgreeToStart(bool start) const;

 private:
  int rank_{0};
  int size_{1};
};

// Rank 0's view of the other ranks.
class MpiWorkerPool : public WorkerPool {
 public:
  explicit MpiWorkerPool(const MpiSession& session);
  std::vector<std::pair<int, RunOutcome>> Pump() override;
  std::optional<int> TakeIdle() override;
  void Assign(int worker, int run_index) override;
  int Busy() const override { return static_cast<int>(busy_.size()); }
  void StopAll() override;

 private:
  int size_;
  std::deque<int> idle_;
  std::set<int> busy_;
};

// A rank other than 0: runs what rank 0 hands out until told to stop.
void ServeAsWorker(const Campaign& campaign, const std::filesystem::path& out_dir);

}  // namespace tandem::campaign
