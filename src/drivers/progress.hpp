#pragma once
/// \file
/// Progress report with an ETA on stderr for long runs: silent for the first two seconds, then a
/// bar redrawn in place on a terminal, or a line every 10 % when stderr is a file or pipe.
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

}  // namespace vawt::drivers
