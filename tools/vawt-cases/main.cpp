// vawt-cases: sweeps as case lists, one folder per case, run locally, by GNU parallel or as a
// Slurm job array, then gathered.
//   vawt-cases make CONFIG --out DIR --sweep KEY=V1,V2,... [--sweep ...]
//                   [--tool modal|transient|transient-rigid]
//   vawt-cases run DIR [--jobs N]        every case not done, N at once
//   vawt-cases run-one DIR ID            one case (what GNU parallel or a Slurm task calls)
//   vawt-cases list DIR [--pending]      the case ids, one a line
//   vawt-cases slurm DIR [--partition P] [--time T] [--cpus-per-task N] [--max-parallel N]
//   vawt-cases gather DIR [--plot]       DIR/results.csv (and the sweep's curves)
#include <iostream>

#include "cli_main.hpp"
#include "drivers/cases.hpp"
#include "io/cases.hpp"

int main(int argc, char** argv) {
  using namespace vawt;
  CLI::App app{
      "vawt-cases: sweeps as case lists (one folder and config per case), run locally, "
      "with GNU parallel or Slurm job arrays, and gathered"};
  app.require_subcommand(1);
  std::string config, dir, id, tool = "transient", partition, time;
  std::vector<std::string> sweeps;
  int jobs = 1, cpus = 1, max_parallel = 0;
  bool pending = false, plot = false;
  auto* make = app.add_subcommand("make", "write a case list: the Cartesian product of the sweeps");
  make->add_option("config", config, "base case config (YAML)")->required();
  make->add_option("--out", dir, "the case list's folder (new or empty)")->required();
  make->add_option("--sweep", sweeps, "KEY=V1,V2,... a config key path and its values")->required();
  make->add_option("--tool", tool, "modal | transient | transient-rigid (default transient)");
  auto* run = app.add_subcommand("run", "run every case not done (resumable)");
  run->add_option("dir", dir, "case list folder")->required();
  run->add_option("--jobs", jobs, "cases at once (default 1)");
  auto* one = app.add_subcommand("run-one", "run one case (skipped if done)");
  one->add_option("dir", dir, "case list folder")->required();
  one->add_option("id", id, "case id (vawt-cases list DIR)")->required();
  auto* list = app.add_subcommand("list", "print the case ids, one a line");
  list->add_option("dir", dir, "case list folder")->required();
  list->add_flag("--pending", pending, "only the cases not done");
  auto* slurm = app.add_subcommand("slurm", "write DIR/slurm.sh (sbatch --array over run-one)");
  slurm->add_option("dir", dir, "case list folder")->required();
  slurm->add_option("--partition", partition, "Slurm partition");
  slurm->add_option("--time", time, "time limit per case (Slurm format)");
  slurm->add_option("--cpus-per-task", cpus, "CPUs (and OpenMP threads) per case");
  slurm->add_option("--max-parallel", max_parallel, "at most N tasks at once (0: no limit)");
  auto* gather = app.add_subcommand("gather", "DIR/results.csv and the sweep's curves");
  gather->add_option("dir", dir, "case list folder")->required();
  gather->add_flag("--plot", plot, "plots of a wind or TSR sweep (gnuplot)");
  cli::parse(app, argc, argv, "vawt-cases");

  return cli::guarded("vawt-cases", [&] {
    const std::string bin = drivers::executable_dir();
    if (*make) {
      std::vector<io::SweepAxis> axes;
      for (const auto& s : sweeps)
        axes.push_back(io::parse_sweep(s));
      const io::CaseList l = io::make_cases(config, axes, tool, dir);
      std::cout << l.cases.size() << " cases (" << l.tool << ") in " << dir << "\n";
      return 0;
    }
    if (jobs < 1) throw core::InputError("--jobs", std::to_string(jobs), "at least 1");
    if (cpus < 1) throw core::InputError("--cpus-per-task", std::to_string(cpus), "at least 1");
    if (max_parallel < 0) {
      throw core::InputError("--max-parallel", std::to_string(max_parallel), "0 or more");
    }
    io::CaseList l = io::read_cases(dir);
    if (*run) {
      const int failed = drivers::run_all(l, {bin, jobs}, std::cout);
      if (failed > 0) {
        std::cout << failed << " of " << l.cases.size() << " cases failed (" << dir
                  << "/cases.csv lists them with their messages)\n";
        return 1;
      }
      std::cout << l.cases.size() << " cases done\n";
      return 0;
    }
    if (*one) {
      return drivers::run_one(l, id, {bin, 1}, std::cout) == "failed" ? 1 : 0;
    }
    if (*list) {
      for (const auto& c : l.cases) {
        if (!pending || c.status != "done") std::cout << c.id << '\n';
      }
      return 0;
    }
    if (*slurm) {
      drivers::SlurmOptions so;
      so.bin_dir = bin;
      so.partition = partition;
      so.time = time;
      so.cpus_per_task = cpus;
      so.max_parallel = max_parallel;
      std::cout << drivers::slurm_script(l, so) << '\n';
      return 0;
    }
    const drivers::GatherResult g = drivers::gather(l, plot, std::cerr);
    std::cout << g.done << " done, " << g.failed << " failed, " << g.pending << " pending; wrote";
    for (const auto& f : g.written)
      std::cout << ' ' << f;
    std::cout << " in " << dir << '\n';
    return g.failed > 0 ? 1 : 0;
  });
}
