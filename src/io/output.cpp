#include "io/output.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace vawt::io {

namespace {

/// The names an earlier run's manifest lists (plain names only: never a path out of `dir`).
std::vector<std::string> read_manifest(const fs::path& dir) {
  std::vector<std::string> names;
  std::ifstream is(dir / kManifestName);
  std::string l;
  while (std::getline(is, l)) {
    if (l.empty() || l[0] == '#' || l == "." || l == ".." || l.find('/') != std::string::npos)
      continue;
    names.push_back(l);
  }
  return names;
}

/// A staging folder of this tool (".staging-PID"): skipped by the emptiness check; one whose
/// process is gone is left over from a killed run and is removed at commit.
bool is_staging_name(const std::string& n, long* pid = nullptr) {
  constexpr const char* kPrefix = ".staging-";
  if (n.rfind(kPrefix, 0) != 0) return false;
  const std::string digits = n.substr(9);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  if (pid) *pid = std::stol(digits);
  return true;
}

}  // namespace

void check_output_dir(const std::string& dir, const std::string& flag) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return;  // created by the run
  if (!fs::is_directory(st)) {
    throw core::InputError(flag, dir, "a directory for the outputs (this is a file)");
  }
  if (fs::exists(fs::path(dir) / kManifestName, ec)) return;  // an earlier run's: replaced
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (is_staging_name(e.path().filename().string())) continue;
    throw core::InputError(flag, dir,
                           "a new or empty folder, or one an earlier vawt run wrote (it has " +
                               std::string(kManifestName) + "); this one holds other files (e.g. " +
                               e.path().filename().string() +
                               "): remove them or choose another folder");
  }
  if (ec) throw core::InputError(flag, dir, "a readable directory (" + ec.message() + ")");
}

Staging::Staging(std::string dir, bool check) : dir_(std::move(dir)) {
  if (check) check_output_dir(dir_);
  std::error_code ec;
  created_ = fs::create_directories(dir_, ec);
  if (ec)
    throw core::InputError("--out", dir_, "a directory that can be created (" + ec.message() + ")");
  staging_ = (fs::path(dir_) / (".staging-" + std::to_string(::getpid()))).string();
  fs::create_directories(staging_, ec);
  if (ec) throw core::InputError("--out", dir_, "a writable directory (" + ec.message() + ")");
}

Staging::Staging(Staging& parent, const std::string& subdir)
    : dir_((fs::path(parent.dir_) / subdir).string()), nested_(true) {
  staging_ = (fs::path(parent.staging_) / subdir).string();
  std::error_code ec;
  fs::create_directories(staging_, ec);
  if (ec) throw core::InputError("--out", dir_, "a writable directory (" + ec.message() + ")");
  parent.names_.push_back(subdir);
}

Staging::~Staging() {
  if (nested_) return;  // inside the parent's staging folder
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!committed_ && created_) fs::remove(dir_, ec);  // only if empty
}

std::string Staging::file(const std::string& name) {
  names_.push_back(name);
  return (fs::path(staging_) / name).string();
}

void Staging::commit() {
  if (nested_) {
    committed_ = true;
    return;
  }
  const fs::path dir(dir_);
  std::error_code ec;
  // the earlier run's outputs go first, so that none of them is left beside the new ones
  for (const auto& n : read_manifest(dir)) {
    fs::remove_all(dir / n, ec);
    if (ec)
      throw core::Error("cannot remove the earlier output " + (dir / n).string() + ": " +
                        ec.message());
  }
  std::vector<std::string> moved;
  for (const auto& n : names_) {
    const fs::path from = fs::path(staging_) / n;
    if (!fs::exists(from)) continue;  // optional outputs (plots) may be missing
    if (std::find(moved.begin(), moved.end(), n) != moved.end()) continue;
    if (fs::is_directory(dir / n)) fs::remove_all(dir / n, ec);
    fs::rename(from, dir / n, ec);
    if (ec)
      throw core::Error("cannot move " + from.string() + " into " + dir_ + ": " + ec.message());
    moved.push_back(n);
  }
  std::sort(moved.begin(), moved.end());
  {
    const fs::path tmp = fs::path(staging_) / kManifestName;
    std::ofstream os(tmp);
    os << "# outputs of the vawt run that wrote this folder (replaced by the next run)\n";
    for (const auto& n : moved)
      os << n << '\n';
    os.close();
    if (!os) throw core::Error("error writing " + tmp.string());
    fs::rename(tmp, dir / kManifestName, ec);
    if (ec)
      throw core::Error("cannot write " + (dir / kManifestName).string() + ": " + ec.message());
  }
  // staging folders left by killed runs (their process is gone)
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    long pid = 0;
    if (is_staging_name(e.path().filename().string(), &pid) && pid != ::getpid() &&
        ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ec2;
      fs::remove_all(e.path(), ec2);
    }
  }
  committed_ = true;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header)
    : os_(path), path_(path) {
  if (!os_) throw core::Error("cannot write " + path);
  cells(header);
}

void CsvWriter::cells(const std::vector<std::string>& c) {
  for (std::size_t i = 0; i < c.size(); ++i)
    os_ << (i ? "," : "") << c[i];
  os_ << '\n';
}

void CsvWriter::close() {
  os_.close();
  if (!os_) throw core::Error("error writing " + path_);
}

void write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream os(path);
  // bytes that are not UTF-8 (a path named in another encoding) are replaced by U+FFFD: a finished
  // run must never fail in its last writer
  os << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  os.close();
  if (!os) throw core::Error("error writing " + path);
}

bool run_gnuplot(const std::string& script_path, std::string* log) {
  // Scripts name their outputs relative to their own folder (they stay valid after commit()).
  const fs::path script = fs::absolute(script_path);
  const std::string err = script.string() + ".log";
  const std::string cmd = "cd '" + script.parent_path().string() + "' && gnuplot '" +
                          script.filename().string() + "' 2> '" + err + "'";
  const int rc = std::system(cmd.c_str());
  if (log) {
    std::ifstream is(err);
    std::ostringstream ss;
    ss << is.rdbuf();
    *log = ss.str();
  }
  std::error_code ec;
  fs::remove(err, ec);
  return rc == 0;
}

void run_gnuplot_scripts(const std::vector<std::string>& scripts, const std::string& tool,
                         std::ostream& log) {
  for (const std::string& gp : scripts) {
    std::string err;
    if (!run_gnuplot(gp, &err)) {
      log << tool << ": warning: plotting " << fs::path(gp).filename().string()
          << " failed (is gnuplot installed?): " << err << '\n';
    }
  }
}

}  // namespace vawt::io
