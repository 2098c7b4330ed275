#include "slurm_cluster.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "support/test_paths.h"

namespace tvm::test {
namespace fs = std::filesystem;
namespace {

const char* const kPrograms[] = {"/usr/sbin/munged",  "/usr/sbin/mungekey", "/usr/sbin/slurmctld",
                                 "/usr/sbin/slurmd",  "/usr/bin/sbatch",    "/usr/bin/squeue",
                                 "/usr/bin/scontrol", "/usr/bin/scancel",   "/usr/bin/sinfo"};

std::string hostName() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  std::string host = name;
  return host.substr(0, host.find('.'));
}

void writeConfig(const fs::path& d, const std::string& host) {
  // Ports of this process's own, so two test runs at once do not meet.
  const int port = 20000 + static_cast<int>(::getpid() % 10000) * 2;
  std::ofstream conf(d / "slurm.conf");
  conf << "ClusterName=tvmtest\n"
       << "SlurmctldHost=" << host << "(127.0.0.1)\n"
       << "SlurmctldPort=" << port << "\nSlurmdPort=" << port + 1 << "\n"
       << "SlurmUser=root\nSlurmdUser=root\n"
       << "AuthType=auth/munge\nCredType=cred/munge\n"
       << "AuthInfo=socket=" << (d / "munge.socket").string() << "\n"
       << "StateSaveLocation=" << (d / "state").string() << "\n"
       << "SlurmdSpoolDir=" << (d / "spool").string() << "\n"
       << "SlurmctldPidFile=" << (d / "slurmctld.pid").string() << "\n"
       << "SlurmdPidFile=" << (d / "slurmd.pid").string() << "\n"
       << "SlurmctldLogFile=" << (d / "log" / "slurmctld.log").string() << "\n"
       << "SlurmdLogFile=" << (d / "log" / "slurmd.log").string() << "\n"
       << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
       << "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
       << "AccountingStorageType=accounting_storage/none\n"
       << "JobCompType=jobcomp/filetxt\nJobCompLoc=" << (d / "jobcomp.txt").string() << "\n"
       << "SchedulerType=sched/backfill\nReturnToService=2\nMpiDefault=none\n"
       << "SwitchType=switch/none\nKillWait=10\nMinJobAge=600\n"
       << "NodeName=" << host << " NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
       << "PartitionName=debug Nodes=" << host << " Default=YES MaxTime=INFINITE State=UP\n";
}

}  // namespace

std::string SlurmCluster::unavailableReason() {
  if (::geteuid() != 0) return "the Slurm tests start munged, slurmctld and slurmd as root";
  for (const char* program : kPrograms)
    if (::access(program, X_OK) != 0)
      return std::string(program) +
             " not found (packaging/install-deps.sh --tests installs "
             "slurm-wlm and munge)";
  return {};
}

SlurmCluster::SlurmCluster() {
  const fs::path d = scratch_.path();
  for (const char* sub : {"state", "spool", "log"})
    fs::create_directories(d / sub);
  const std::string host = hostName();
  writeConfig(d, host);
  ::setenv("SLURM_CONF", (d / "slurm.conf").c_str(), 1);
  const CommandResult key =
      runCommand({"/usr/sbin/mungekey", "--create", "--keyfile=" + (d / "munge.key").string()});
  if (key.exitCode != 0) throw std::runtime_error("mungekey failed: " + key.err);
  daemons_.push_back(std::make_unique<RunningCommand>(std::vector<std::string>{
      "/usr/sbin/munged", "--foreground", "--force", "--socket=" + (d / "munge.socket").string(),
      "--key-file=" + (d / "munge.key").string(), "--pid-file=" + (d / "munged.pid").string(),
      "--log-file=" + (d / "log" / "munged.log").string(),
      "--seed-file=" + (d / "munged.seed").string()}));
  for (int i = 0; i < 100 && !fs::exists(d / "munge.socket"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const std::string conf = (d / "slurm.conf").string();
  daemons_.push_back(std::make_unique<RunningCommand>(
      std::vector<std::string>{"/usr/sbin/slurmctld", "-D", "-f", conf}));
  daemons_.push_back(std::make_unique<RunningCommand>(
      std::vector<std::string>{"/usr/sbin/slurmd", "-D", "-f", conf}));
  // Up once the node is idle (sinfo answers only when slurmctld does; idle once slurmd
  // registered).
  for (int i = 0; i < 300; ++i) {
    const CommandResult info = run({"/usr/bin/sinfo", "--noheader", "--format", "%t"});
    if (info.exitCode == 0 && info.out.find("idle") != std::string::npos) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  throw std::runtime_error("the test cluster did not come up:\n" + logs());
}

SlurmCluster::~SlurmCluster() {
  for (auto it = daemons_.rbegin(); it != daemons_.rend(); ++it) {
    (*it)->signal(SIGTERM);
    (*it)->wait();
  }
  ::unsetenv("SLURM_CONF");
}

CommandResult SlurmCluster::run(std::vector<std::string> arguments) const {
  return runCommand(arguments);
}

std::string SlurmCluster::logs() const {
  const fs::path d = scratch_.path() / "log";
  return "slurmctld.log:\n" + test::fileBytes(d / "slurmctld.log") + "\nslurmd.log:\n" +
         test::fileBytes(d / "slurmd.log");
}

}  // namespace tvm::test
