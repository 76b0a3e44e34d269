#pragma once
/// \file
/// Writing results so that a failed run leaves nothing behind and a crash never leaves a truncated
/// file that looks complete: files are written into a hidden staging folder inside the output
/// directory and moved into place by commit(); a Staging destroyed without commit() removes its
/// folder.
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

class Staging {
 public:
  explicit Staging(std::string dir);
  ~Staging();
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;

  /// Path of a file to write (inside the staging folder); remembered for commit().
  std::string file(const std::string& name);
  /// Moves every staged file into the output directory (created if needed).
  void commit();
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, staging_;
  std::vector<std::string> names_;
  bool created_ = false;  ///< this run created dir_
  bool committed_ = false;
};

/// CSV with a header row; numbers written with 10 significant digits.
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
