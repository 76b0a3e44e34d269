#pragma once
/// \file
/// Strict YAML reading for configs: every key a reader asks for is recorded, and finish() rejects
/// keys nobody asked for, so a misspelt key is an error, never silently ignored. Errors are
/// core::InputError with the full key path ("geometry.arc_radius_m"), the bad value and what was
/// expected.
///
/// Usage:
///   vawt::io::Node root = vawt::io::Node::load_file("configs/sandia-17m.yaml");
///   vawt::io::Node g = root.child("geometry");
///   double R = g.positive("equator_radius_m", "an equator radius in metres");
///   g.finish();
#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace vawt::io {

class Node {
 public:
  /// Parses a file; throws core::InputError (file name, line) on a YAML syntax error.
  static Node load_file(const std::string& path);
  /// Parses text (for tests).
  static Node load_string(const std::string& text, const std::string& name = "<string>");

  const std::string& path() const { return path_; }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const;
  /// True if the key holds a single value (not a map or list).
  bool child_is_scalar(const std::string& key) const;

  /// Required child map or sequence.
  Node child(const std::string& key) const;
  /// Optional child.
  std::optional<Node> optional_child(const std::string& key) const;
  /// Elements of a sequence node.
  std::vector<Node> elements() const;

  double number(const std::string& key, const std::string& expected) const;
  double number_or(const std::string& key, double fallback, const std::string& expected) const;
  double positive(const std::string& key, const std::string& expected) const;
  double positive_or(const std::string& key, double fallback, const std::string& expected) const;
  double non_negative_or(const std::string& key, double fallback,
                         const std::string& expected) const;
  int integer(const std::string& key, const std::string& expected) const;
  int integer_or(const std::string& key, int fallback, const std::string& expected) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string text(const std::string& key, const std::string& expected) const;
  std::string text_or(const std::string& key, const std::string& fallback,
                      const std::string& expected) const;
  /// One of `choices`.
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices) const;
  /// This node as a number (for sequence elements).
  double as_number(const std::string& expected) const;

  /// Declares the keys this map may hold and rejects any other at once (before a missing-key error
  /// could hide a misspelling), suggesting the nearest allowed key.
  void expect_keys(const std::vector<std::string>& keys) const;
  /// Throws for the first key of this map that no accessor asked for.
  void finish() const;
  /// Marks a key as known without reading it (handled elsewhere).
  void ignore(const std::string& key) const;

 private:
  Node(YAML::Node node, std::string path, std::shared_ptr<const std::string> file);
  std::string key_path(const std::string& key) const;
  YAML::Node get(const std::string& key) const;  ///< records the key; may be undefined
  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& expected) const;

  YAML::Node node_;
  std::string path_;                             ///< key path of this node ("" at the root)
  std::shared_ptr<const std::string> file_;      ///< file name for messages
  std::shared_ptr<std::set<std::string>> used_;  ///< keys of this map asked for
};

}  // namespace vawt::io
