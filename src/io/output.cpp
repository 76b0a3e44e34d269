#include "io/output.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace vawt::io {

Staging::Staging(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  created_ = fs::create_directories(dir_, ec);
  if (ec)
    throw core::InputError("--out", dir_, "a directory that can be created (" + ec.message() + ")");
  staging_ = (fs::path(dir_) / (".staging-" + std::to_string(::getpid()))).string();
  fs::create_directories(staging_, ec);
  if (ec) throw core::InputError("--out", dir_, "a writable directory (" + ec.message() + ")");
}

Staging::~Staging() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!committed_ && created_) fs::remove(dir_, ec);  // only if empty
}

std::string Staging::file(const std::string& name) {
  names_.push_back(name);
  return (fs::path(staging_) / name).string();
}

void Staging::commit() {
  for (const auto& n : names_) {
    const fs::path from = fs::path(staging_) / n;
    if (!fs::exists(from)) continue;  // optional outputs (plots) may be missing
    std::error_code ec;
    fs::rename(from, fs::path(dir_) / n, ec);
    if (ec)
      throw core::Error("cannot move " + from.string() + " into " + dir_ + ": " + ec.message());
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
  os << j.dump(2) << '\n';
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
