#pragma once
/// \file
/// Long runs: a progress report with an ETA on stderr (silent for the first two seconds, then a
/// bar redrawn in place on a terminal, or a line every 10 % when stderr is a file or pipe), and
/// Ctrl-C: install_interrupt_handler() makes the first SIGINT set a flag that the long loops
/// (the rigid and aeroelastic marches, sweeps, the design search and its verification) poll
/// between steps; they stop, the tool writes what was computed marked partial and exits with
/// status 130. A second SIGINT ends the process at once (the default action).
///
/// Usage:
///   const std::atomic<bool>& stop = vawt::drivers::install_interrupt_handler();
///   for (...) { if (stop.load()) break; ... }
#include <atomic>
#include <chrono>
#include <string>

namespace vawt::drivers {

class Progress {
 public:
  /// \param enabled false for --quiet
  /// \param work_exponent the work done so far grows like done^exponent (2 for a free wake whose
  ///        cost per step grows with its size), used for the ETA
  Progress(std::string label, long total, bool enabled, double work_exponent = 1.0);
  /// Reports `done` of `total` units.
  void update(long done);
  /// Ends the bar (prints the total time if anything was shown).
  void finish();

 private:
  std::string label_;
  long total_;
  bool enabled_;
  double exponent_;
  bool tty_;
  bool shown_ = false;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
};

/// Installs the SIGINT handler (idempotent) and returns the flag it sets.
const std::atomic<bool>& install_interrupt_handler();
/// True once SIGINT arrived (false if the handler was never installed).
bool interrupted();

/// Exit status of a run stopped by SIGINT (128 + SIGINT, the shell's convention).
inline constexpr int kExitInterrupted = 130;

}  // namespace vawt::drivers
