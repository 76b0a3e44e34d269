#include "io/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"

namespace vawt::io {

using core::InputError;

Node::Node(YAML::Node node, std::string path, std::shared_ptr<const std::string> file)
    : node_(std::move(node)),
      path_(std::move(path)),
      file_(std::move(file)),
      used_(std::make_shared<std::set<std::string>>()) {}

namespace {

/// The largest config read [bytes]: shipped configs are a few kB; anything this large is not a
/// config (a data file or a binary given by mistake) and is refused before it is parsed.
constexpr std::uintmax_t kMaxConfigBytes = 16u << 20;

/// "file:line" for messages, line 1-based.
std::string at_line(const std::string& file, std::size_t line) {
  return file + ":" + std::to_string(line);
}

/// Checks that `text` is UTF-8 (the JSON summaries and every message are); InputError naming the
/// file, the line and the first bad byte (in hex: the byte itself is not printable).
void check_utf8(const std::string& text, const std::string& file) {
  std::size_t line = 1, i = 0;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  while (i < text.size()) {
    const unsigned char c = byte(i);
    std::size_t len = 0;
    unsigned min = 0;
    if (c < 0x80) {
      if (c == '\n') ++line;
      ++i;
      continue;
    }
    if ((c & 0xE0) == 0xC0) {
      len = 2;
      min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      min = 0x10000;
    }
    bool ok = len > 0 && i + len <= text.size();
    unsigned cp = len == 2 ? (c & 0x1Fu) : len == 3 ? (c & 0x0Fu) : (c & 0x07u);
    for (std::size_t k = 1; ok && k < len; ++k) {
      ok = (byte(i + k) & 0xC0) == 0x80;
      cp = (cp << 6) | (byte(i + k) & 0x3Fu);
    }
    ok = ok && cp >= min && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      throw InputError(at_line(file, line) + ": byte " + hex +
                       " is not UTF-8; expected a UTF-8 text file (save it as UTF-8)");
    }
    i += len;
  }
}

/// Every map key a scalar, and no key twice in one map (yaml-cpp would keep the first silently):
/// InputError naming both lines.
void check_keys(const YAML::Node& n, const std::string& file, const std::string& path) {
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      check_keys(n[i], file, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!n.IsMap()) return;
  std::map<std::string, int> seen;  // key -> its line (1-based)
  for (const auto& kv : n) {
    const int line = kv.first.Mark().line + 1;
    if (!kv.first.IsScalar()) {
      throw InputError(at_line(file, static_cast<std::size_t>(line)) + ": " +
                       (path.empty() ? "" : path + ": ") +
                       "a key that is a list or map; expected a plain key name");
    }
    const std::string k = kv.first.Scalar();
    const std::string kp = path.empty() ? k : path + "." + k;
    const auto [it, fresh] = seen.emplace(k, line);
    if (!fresh) {
      throw InputError(file + ": " + kp + ": given twice (lines " + std::to_string(it->second) +
                       " and " + std::to_string(line) + "); expected each key once");
    }
    check_keys(kv.second, file, kp);
  }
}

/// The whole file as text: InputError naming the path for a missing file, a directory, an
/// unreadable file or one too large to be a config.
std::string read_text(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw InputError(path, "", "an existing YAML config file (no such file)");
  if (fs::is_directory(st)) {
    throw InputError(path, "a directory", "a YAML config file (give the file inside it)");
  }
  if (fs::is_regular_file(st) && fs::file_size(path, ec) > kMaxConfigBytes) {
    throw InputError(path, std::to_string(fs::file_size(path, ec)) + " bytes",
                     "a YAML config of at most " + std::to_string(kMaxConfigBytes) + " bytes");
  }
  std::ifstream is(path, std::ios::binary);
  if (!is) throw InputError(path, "", "a readable YAML config file (permission denied?)");
  std::ostringstream ss;
  ss << is.rdbuf();
  if (is.bad()) throw InputError(path, "", "a readable YAML config file (read error)");
  std::string text = ss.str();
  if (text.size() > kMaxConfigBytes) {
    throw InputError(path, "more than " + std::to_string(kMaxConfigBytes) + " bytes",
                     "a YAML config of at most " + std::to_string(kMaxConfigBytes) + " bytes");
  }
  return text;
}

}  // namespace

Node Node::load_file(const std::string& path) {
  return load_string(read_text(path), path);
}

Node Node::load_string(const std::string& text, const std::string& name) {
  check_utf8(text, name);
  try {
    YAML::Node n = YAML::Load(text);
    if (!n.IsMap()) throw InputError(name + ": the config must be a YAML map of sections");
    check_keys(n, name, "");
    return Node(n, "", std::make_shared<const std::string>(name));
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                     ": " + e.msg);
  }
}

std::string Node::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

namespace {
/// Levenshtein distance, for "did you mean" on misspelt keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

void Node::fail(const std::string& key, const std::string& value,
                const std::string& expected) const {
  throw InputError(*file_ + ": " + key_path(key), value, expected);
}

void Node::expect_keys(const std::vector<std::string>& keys) const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), k) != keys.end()) continue;
    std::string best;
    std::size_t best_d = 4;
    for (const auto& c : keys) {
      const std::size_t d = edit_distance(k, c);
      if (d < best_d) {
        best_d = d;
        best = c;
      }
    }
    std::string list;
    for (const auto& c : keys)
      list += (list.empty() ? "" : ", ") + c;
    throw InputError(*file_ + ": " + key_path(k) + ": unknown key; " +
                     (best.empty() ? "expected one of " + list : "did you mean '" + best + "'?"));
  }
}

bool Node::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined();
}

bool Node::child_is_scalar(const std::string& key) const {
  return has(key) && node_[key].IsScalar();
}

YAML::Node Node::get(const std::string& key) const {
  used_->insert(key);
  if (!node_.IsMap()) fail(key, "", "a map containing this key");
  return node_[key];
}

void Node::ignore(const std::string& key) const {
  used_->insert(key);
}

Node Node::child(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "", "a section (map or list)");
  if (n.IsScalar()) fail(key, n.Scalar(), "a section (map or list), not a single value");
  return Node(n, key_path(key), file_);
}

std::optional<Node> Node::optional_child(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  if (n.IsScalar()) fail(key, n.Scalar(), "a section (map or list), not a single value");
  return Node(n, key_path(key), file_);
}

std::vector<Node> Node::elements() const {
  if (!node_.IsSequence()) {
    throw InputError(*file_ + ": " + path_, node_.IsScalar() ? node_.Scalar() : "a map", "a list");
  }
  std::vector<Node> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.push_back(Node(node_[i], path_ + "[" + std::to_string(i) + "]", file_));
  }
  return out;
}

namespace {
bool parse_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return std::isfinite(out);
}
std::string show(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "";
}
}  // namespace

double Node::as_number(const std::string& expected) const {
  double v = 0.0;
  if (!parse_double(node_, v)) throw InputError(*file_ + ": " + path_, show(node_), expected);
  return v;
}

double Node::number(const std::string& key, const std::string& expected) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "", expected);
  double v = 0.0;
  if (!parse_double(n, v)) fail(key, show(n), expected);
  return v;
}

double Node::number_or(const std::string& key, double fallback, const std::string& expected) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  double v = 0.0;
  if (!parse_double(n, v)) fail(key, show(n), expected);
  return v;
}

double Node::positive(const std::string& key, const std::string& expected) const {
  const double v = number(key, expected);
  if (!(v > 0.0)) fail(key, core::format_number(v), expected);
  return v;
}

double Node::positive_or(const std::string& key, double fallback,
                         const std::string& expected) const {
  if (!has(key)) {
    used_->insert(key);
    return fallback;
  }
  return positive(key, expected);
}

double Node::non_negative_or(const std::string& key, double fallback,
                             const std::string& expected) const {
  const double v = number_or(key, fallback, expected);
  if (!(v >= 0.0)) fail(key, core::format_number(v), expected);
  return v;
}

int Node::integer(const std::string& key, const std::string& expected) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "", expected);
  try {
    if (!n.IsScalar()) fail(key, show(n), expected);
    const long v = n.as<long>();
    if (v < -1000000000L || v > 1000000000L) fail(key, show(n), expected);
    return static_cast<int>(v);
  } catch (const YAML::Exception&) {
    fail(key, show(n), expected);
  }
}

int Node::integer_or(const std::string& key, int fallback, const std::string& expected) const {
  if (!has(key)) {
    used_->insert(key);
    return fallback;
  }
  return integer(key, expected);
}

bool Node::boolean_or(const std::string& key, bool fallback) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  try {
    if (!n.IsScalar()) fail(key, show(n), "true or false");
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, show(n), "true or false");
  }
}

std::string Node::text(const std::string& key, const std::string& expected) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "", expected);
  if (!n.IsScalar()) fail(key, show(n), expected);
  return n.Scalar();
}

std::string Node::text_or(const std::string& key, const std::string& fallback,
                          const std::string& expected) const {
  if (!has(key)) {
    used_->insert(key);
    return fallback;
  }
  return text(key, expected);
}

std::string Node::choice_or(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& choices) const {
  std::string expected = "one of";
  for (std::size_t i = 0; i < choices.size(); ++i) {
    expected += (i ? ", " : " ") + choices[i];
  }
  const std::string v = text_or(key, fallback, expected);
  for (const auto& c : choices) {
    if (v == c) return v;
  }
  fail(key, v, expected);
}

void Node::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (used_->count(key) == 0) {
      std::string known;
      for (const auto& k : *used_)
        known += (known.empty() ? "" : ", ") + k;
      throw InputError(*file_ + ": " + key_path(key) + ": unknown key; expected " +
                       (known.empty() ? std::string("no keys here") : "one of " + known));
    }
  }
}

}  // namespace vawt::io
