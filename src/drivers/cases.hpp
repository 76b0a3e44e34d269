#pragma once
/// \file
/// Running and gathering a case list (io/cases.hpp) behind `vawt-cases`.
///
/// run_one: runs one case's tool (vawt-modal, vawt-transient or vawt-transient --rigid, found in
/// `bin_dir`) on its config as a child process, output into DIR/ID/out (removed first), stdout and
/// stderr into DIR/ID/log.txt, then writes DIR/ID/status.json. A case already done is skipped: a
/// killed run (or job array) resumed does only the missing cases. The tool's own staging means a
/// killed case leaves no summary.json, so it is never taken for done.
/// run_all: run_one over the pending cases on `jobs` worker threads (each one child process),
/// then cases.csv with every status. Deterministic: each case's numbers depend only on its config.
/// gather: DIR/results.csv (case id, the swept values, status, each case's summary scalars: the
/// numeric top-level keys of its summary.json); when the only axis with several values is the
/// wind (wind.tsr, wind.wind_speed_mps or wind.wind_speed_mph), the single-process sweep's curve
/// too: power_curve.csv for transient-rigid, vibratory_stress.csv for the aeroelastic transient,
/// and fatigue.csv over the wind distribution when the cases' config has a fatigue section.
/// slurm_script: DIR/slurm.sh, an `sbatch --array=1-N` script whose task i runs case i.
///
/// Usage:
///   auto list = vawt::io::read_cases(dir);
///   vawt::drivers::run_all(list, {bin_dir, 2}, std::cout);
///   vawt::drivers::gather(list, true, std::cout);
#include <iosfwd>
#include <string>

#include "io/cases.hpp"

namespace vawt::drivers {

struct CaseRunOptions {
  std::string bin_dir;  ///< where vawt-modal and vawt-transient are
  int jobs = 1;         ///< cases at once (run_all)
};

/// The folder of the running executable (/proc/self/exe; the tools are installed side by side).
std::string executable_dir();

/// Runs one case; returns its status ("done", "failed", or "skipped" when it was done already).
std::string run_one(const io::CaseList& list, const std::string& id, const CaseRunOptions& o,
                    std::ostream& log);
/// Runs every case not done; returns the number of failed cases.
int run_all(io::CaseList& list, const CaseRunOptions& o, std::ostream& log);

struct GatherResult {
  int done = 0, failed = 0, pending = 0;
  std::vector<std::string> written;  ///< files written into DIR
};
GatherResult gather(io::CaseList& list, bool plot, std::ostream& log);

struct SlurmOptions {
  std::string bin_dir;    ///< where vawt-cases is
  std::string partition;  ///< --partition ("": the cluster's default)
  std::string time;       ///< --time per task ("": the partition's default)
  int cpus_per_task = 1;  ///< --cpus-per-task (also OMP_NUM_THREADS)
  int max_parallel = 0;   ///< %N limit of running tasks (0: none)
};
/// Writes DIR/slurm.sh and returns its path.
std::string slurm_script(const io::CaseList& list, const SlurmOptions& o);

}  // namespace vawt::drivers
