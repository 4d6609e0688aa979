#pragma once

// Private to config/: the strict YAML reader and the matching writer. A component's fields are
// listed once, in a describe(visitor, struct) template; reading and printing both run it, so
// the resolved printout can never drift from what the parser accepts.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "config/config_error.hpp"

namespace cellguard::config {

/// A value check: returns "" when the value is acceptable, else the reason ("must be > 0").
template <class T>
using Check = std::function<std::string(const T&)>;

Check<double> greaterThan(double limit);
Check<double> atLeast(double limit);
Check<double> between(double lo, double hi);  ///< inclusive
Check<int> atLeastInt(int limit);
Check<int> betweenInt(int lo, int hi);
Check<std::string> nonEmpty();
Check<std::string> oneOf(const std::vector<std::string>& names);

/// Reads one YAML map strictly: every key must be claimed by a field, section or list call,
/// values must have the right type and pass their check. finish() reports unclaimed keys.
class Reader {
 public:
  static constexpr bool kReading = true;

  /// `overridden` lists the --set "key.path=value" strings (list items by index); errors under
  /// their keys name the override instead of a line number.
  Reader(const YAML::Node& node, std::string file, std::string path, std::filesystem::path base_dir,
         std::shared_ptr<const std::set<std::string>> overridden = nullptr);

  void field(const char* key, double& value, const Check<double>& check = {}, const char* doc = "",
             bool required = false);
  void field(const char* key, int& value, const Check<int>& check = {}, const char* doc = "",
             bool required = false);
  void field(const char* key, bool& value, const char* doc = "");
  void field(const char* key, std::string& value, const Check<std::string>& check = {},
             const char* doc = "", bool required = false);
  /// A list of non-empty names, e.g. [a, b, c]; `count` > 0 demands exactly that many.
  void names(const char* key, std::vector<std::string>& value, size_t count, const char* doc = "");
  template <size_t N>
  void field(const char* key, std::array<double, N>& value, const char* /*doc*/ = "",
             bool required = false) {
    readNumbers(key, value.data(), N, required);
  }
  void field(const char* key, Eigen::Vector3d& value, const Check<double>& each = {},
             const char* doc = "", bool required = false);
  /// A pose given as {xyz: [m, m, m], rpy: [rad, rad, rad]} with R = Rz(yaw) Ry(pitch) Rx(roll).
  void pose(const char* key, Eigen::Isometry3d& value, const char* doc = "", bool required = false);

  /// A nested map; fn(Reader&) describes its fields. A missing optional section keeps defaults.
  template <class Fn>
  void section(const char* key, Fn&& fn, bool required = false) {
    YAML::Node child = claim(key, required);
    if (!child) return;
    expectMap(child, key);
    Reader sub(child, file_, join(key), base_dir_, overridden_);
    fn(sub);
    sub.finish();
  }

  /// A sequence of maps; fn(Reader&, T&) describes one item. Replaces the default items.
  template <class T, class Fn>
  void list(const char* key, std::vector<T>& items, Fn&& fn, bool required = false) {
    YAML::Node child = claim(key, required);
    if (!child) return;
    if (!child.IsSequence()) fail(join(key), "expected a list", child);
    items.clear();
    for (size_t i = 0; i < child.size(); ++i) {
      const std::string item_path = join(key) + "[" + std::to_string(i) + "]";
      expectMap(child[i], item_path);
      Reader sub(child[i], file_, item_path, base_dir_, overridden_);
      items.emplace_back();
      fn(sub, items.back());
      sub.finish();
    }
  }

  /// True when the map has this key (without claiming it).
  bool has(const char* key) const { return static_cast<bool>(node_[key]); }
  /// Throws a ConfigError for this map's key.
  [[noreturn]] void error(const char* key, const std::string& reason) const;
  /// Reports keys no call claimed, naming the closest known key.
  void finish() const;

  const std::string& file() const { return file_; }
  const std::filesystem::path& baseDir() const { return base_dir_; }

 private:
  YAML::Node claim(const char* key, bool required);
  void expectMap(const YAML::Node& node, const std::string& path) const;
  void readNumbers(const char* key, double* out, size_t n, bool required);
  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& path, const std::string& reason,
                         const YAML::Node& at) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::filesystem::path base_dir_;
  std::shared_ptr<const std::set<std::string>> overridden_;
  std::set<std::string> claimed_;
};

/// Emits the same description as YAML, with each field's doc string as a trailing comment.
class Writer {
 public:
  static constexpr bool kReading = false;

  explicit Writer(YAML::Emitter& out) : out_(out) {}

  void field(const char* key, double& value, const Check<double>& = {}, const char* doc = "",
             bool = false);
  void field(const char* key, int& value, const Check<int>& = {}, const char* doc = "",
             bool = false);
  void field(const char* key, bool& value, const char* doc = "");
  void field(const char* key, std::string& value, const Check<std::string>& = {},
             const char* doc = "", bool = false);
  void names(const char* key, std::vector<std::string>& value, size_t count, const char* doc = "");
  template <size_t N>
  void field(const char* key, std::array<double, N>& value, const char* doc = "", bool = false) {
    writeNumbers(key, value.data(), N, doc);
  }
  void field(const char* key, Eigen::Vector3d& value, const Check<double>& = {},
             const char* doc = "", bool = false);
  void pose(const char* key, Eigen::Isometry3d& value, const char* doc = "", bool = false);

  template <class Fn>
  void section(const char* key, Fn&& fn, bool = false) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    fn(*this);
    out_ << YAML::EndMap;
  }
  template <class T, class Fn>
  void list(const char* key, std::vector<T>& items, Fn&& fn, bool = false) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (T& item : items) {
      out_ << YAML::BeginMap;
      fn(*this, item);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  bool has(const char*) const { return false; }

 private:
  void comment(const char* doc);
  void writeNumbers(const char* key, const double* values, size_t n, const char* doc);

  YAML::Emitter& out_;
};

/// Parses YAML text; a syntax error is a ConfigError naming `file_label` and the line.
YAML::Node parseYamlText(const std::string& text, const std::string& file_label);

/// Loads a YAML file; a missing file or a syntax error is a ConfigError naming the file.
/// A leading OpenCV "%YAML:1.0" directive is accepted.
YAML::Node loadYamlFile(const std::filesystem::path& path);

/// Sets one dotted key path (e.g. "zones.danger_margin") in a YAML tree to a scalar or
/// flow value ("0.25", "[1, 2]"). Throws ConfigError when a list index does not exist.
void setKeyPath(YAML::Node root, const std::string& key_path, const std::string& value,
                const std::string& file);

}  // namespace cellguard::config
