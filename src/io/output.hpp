#pragma once
/// \file
/// Writing results so that a failed run leaves nothing behind, a crash never leaves a truncated
/// file that looks complete, and two runs never mix in one folder.
///
/// Staging: files are written into a hidden staging folder inside the output directory and moved
/// into place by commit(); a Staging destroyed without commit() removes its folder.
///
/// Output-folder policy (README "Output folders"): the output directory must be new, empty, or
/// written by an earlier vawt run, which the manifest `.vawt-run` (one file name per line) marks.
/// Any other non-empty folder is refused (core::InputError on --out, before anything is
/// computed: check_output_dir). commit() first removes every file and folder the earlier run's
/// manifest lists, then moves the new files in and writes the new manifest, so the folder holds
/// exactly one run's outputs (plus whatever the user put there, which is never touched).
///
/// Usage:
///   vawt::io::Staging out("results/sandia");
///   vawt::io::CsvWriter csv(out.file("campbell.csv"), {"rpm", "mode", "freq_hz"});
///   csv.row(50.6, 1, 1.53);
///   csv.close();
///   out.commit();
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace vawt::io {

/// The manifest of a folder's outputs (one name per line, after a comment line).
inline constexpr const char* kManifestName = ".vawt-run";

/// Checks the output-folder policy for `dir` without creating anything: InputError naming
/// `flag` if it is not a directory, or a non-empty folder that no vawt run wrote.
void check_output_dir(const std::string& dir, const std::string& flag = "--out");

class Staging {
 public:
  /// `check`: apply the output-folder policy (check_output_dir); false for a folder another part
  /// of the run owns and has checked, e.g. a case list's, which gather writes into.
  explicit Staging(std::string dir, bool check = true);
  /// A sub-folder of `parent`'s outputs (e.g. "best-modal"): its files are written straight into
  /// the parent's staging folder and moved, replaced and listed with the parent's.
  Staging(Staging& parent, const std::string& subdir);
  ~Staging();
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;

  /// Path of a file to write (inside the staging folder); remembered for commit().
  std::string file(const std::string& name);
  /// Replaces the earlier run's outputs (those its manifest lists) by the staged files and writes
  /// the new manifest. A sub-folder's commit() does nothing: its parent's moves it.
  void commit();
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, staging_;
  std::vector<std::string> names_;
  bool created_ = false;  ///< this run created dir_
  bool committed_ = false;
  bool nested_ = false;  ///< a sub-folder of another Staging
};

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& header);
  template <class... T>
  void row(const T&... values) {
    std::ostringstream line;
    line.precision(10);
    bool first = true;
    ((line << (first ? "" : ",") << values, first = false), ...);
    os_ << line.str() << '\n';
  }
  /// Writes a row of already formatted cells.
  void cells(const std::vector<std::string>& cells);
  void close();

 private:
  std::ofstream os_;
  std::string path_;
};

void write_json(const std::string& path, const nlohmann::json& j);

/// Runs gnuplot on a script from the script's folder (so it names outputs relatively); returns
/// false (and leaves the decision to the caller) if gnuplot is missing or fails. `log` receives
/// gnuplot's stderr.
bool run_gnuplot(const std::string& script_path, std::string* log = nullptr);
/// Runs each script; a failure is a warning on `log` ("TOOL: warning: plotting X failed ..."),
/// never an error: the numbers are already written.
void run_gnuplot_scripts(const std::vector<std::string>& scripts, const std::string& tool,
                         std::ostream& log);

}  // namespace vawt::io
