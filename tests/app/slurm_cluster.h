#pragma once
// A real one-node Slurm cluster on this machine for the farm's tests: munged, slurmctld and
// slurmd started as root with a generated slurm.conf in a scratch folder (ports of their
// own, state, spool, logs and pid files there, the job-completion file, no accounting), and
// stopped when the object goes. SLURM_CONF is set for this process, so every Slurm command
// the tests and `tvm farm` run talks to it.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm::test {

class SlurmCluster {
 public:
  // Why the cluster cannot run here (not root, a program missing), or empty.
  static std::string unavailableReason();

  // Starts the daemons and waits until the node takes jobs. Throws std::runtime_error with
  // the daemons' logs when they do not come up.
  SlurmCluster();
  ~SlurmCluster();  // stops them (TERM, then waits)
  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;

  const std::filesystem::path& folder() const { return scratch_.path(); }
  // A Slurm command (sinfo, squeue, scontrol, scancel) run as a process.
  CommandResult run(std::vector<std::string> arguments) const;
  std::string logs() const;

 private:
  ScratchDir scratch_;
  std::vector<std::unique_ptr<RunningCommand>> daemons_;  // munged, slurmctld, slurmd
};

}  // namespace tvm::test
