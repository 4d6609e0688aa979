#include "config/yaml_io.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace cellguard::config {
namespace {

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The shortest text that reads back as exactly v, so a printed config re-loads bit for bit.
std::string exactNumber(double v) {
  if (v == 0.0) return "0";
  for (int precision = 6; precision < 17; ++precision) {
    std::ostringstream s;
    s.precision(precision);
    s << v;
    if (std::stod(s.str()) == v) return s.str();
  }
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string describeNode(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

std::string lineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return "";
  return " (line " + std::to_string(mark.line + 1) + ")";
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

double toDouble(const YAML::Node& node, bool& ok) {
  ok = false;
  if (!node.IsScalar()) return 0.0;
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v) || !std::isfinite(v)) return 0.0;
  ok = true;
  return v;
}

}  // namespace

Check<double> greaterThan(double limit) {
  return [limit](const double& v) {
    return v > limit ? std::string() : "must be > " + formatNumber(limit);
  };
}
Check<double> atLeast(double limit) {
  return [limit](const double& v) {
    return v >= limit ? std::string() : "must be >= " + formatNumber(limit);
  };
}
Check<double> between(double lo, double hi) {
  return [lo, hi](const double& v) {
    return (v >= lo && v <= hi) ? std::string()
                                : "must be in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]";
  };
}
Check<int> atLeastInt(int limit) {
  return [limit](const int& v) {
    return v >= limit ? std::string() : "must be >= " + std::to_string(limit);
  };
}
Check<int> betweenInt(int lo, int hi) {
  return [lo, hi](const int& v) {
    return (v >= lo && v <= hi)
               ? std::string()
               : "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  };
}
Check<std::string> nonEmpty() {
  return [](const std::string& v) { return v.empty() ? "must not be empty" : std::string(); };
}
Check<std::string> oneOf(const std::vector<std::string>& names) {
  return [names](const std::string& v) {
    for (const auto& n : names)
      if (n == v) return std::string();
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    return "must be one of: " + all;
  };
}

ConfigError::ConfigError(const std::string& file, const std::string& key_path,
                         const std::string& reason)
    : std::runtime_error(file + ": " + (key_path.empty() ? "" : key_path + ": ") + reason),
      file_(file),
      key_path_(key_path),
      reason_(reason) {}

Reader::Reader(const YAML::Node& node, std::string file, std::string path,
               std::filesystem::path base_dir,
               std::shared_ptr<const std::set<std::string>> overridden)
    : node_(node),
      file_(std::move(file)),
      path_(std::move(path)),
      base_dir_(std::move(base_dir)),
      overridden_(std::move(overridden)) {}

void Reader::fail(const std::string& path, const std::string& reason, const YAML::Node& at) const {
  if (overridden_) {
    // Overrides address list items as "cameras.0.x"; error paths print them as "cameras[0].x".
    for (const std::string& o : *overridden_) {
      std::string printed;
      std::stringstream parts(o.substr(0, o.find('=')));
      for (std::string part; std::getline(parts, part, '.');) {
        const bool index = part.find_first_not_of("0123456789") == std::string::npos;
        printed += index ? "[" + part + "]" : (printed.empty() ? "" : ".") + part;
      }
      if (path.rfind(printed, 0) == 0)
        throw ConfigError(file_, path, reason + " (from --set " + o + ")");
    }
  }
  throw ConfigError(file_, path, reason + lineOf(at));
}

void Reader::error(const char* key, const std::string& reason) const {
  const YAML::Node at = node_[key];
  fail(join(key), reason, at ? at : node_);
}

YAML::Node Reader::claim(const char* key, bool required) {
  claimed_.insert(key);
  YAML::Node child = node_[key];
  if (!child) {
    if (required) fail(join(key), "missing required key", node_);
    return YAML::Node(YAML::NodeType::Undefined);
  }
  if (child.IsNull()) fail(join(key), "has no value", child);
  return child;
}

void Reader::expectMap(const YAML::Node& node, const std::string& path) const {
  if (!node.IsMap()) fail(path, "expected a map of keys, got " + describeNode(node), node);
}

void Reader::field(const char* key, double& value, const Check<double>& check, const char*,
                   bool required) {
  YAML::Node n = claim(key, required);
  if (!n) return;
  bool ok = false;
  const double v = toDouble(n, ok);
  if (!ok) fail(join(key), "expected a number, got " + describeNode(n), n);
  if (check) {
    const std::string why = check(v);
    if (!why.empty()) fail(join(key), why + ", got " + n.Scalar(), n);
  }
  value = v;
}

void Reader::field(const char* key, int& value, const Check<int>& check, const char*,
                   bool required) {
  YAML::Node n = claim(key, required);
  if (!n) return;
  int v = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v))
    fail(join(key), "expected an integer, got " + describeNode(n), n);
  if (check) {
    const std::string why = check(v);
    if (!why.empty()) fail(join(key), why + ", got " + n.Scalar(), n);
  }
  value = v;
}

void Reader::field(const char* key, bool& value, const char*) {
  YAML::Node n = claim(key, false);
  if (!n) return;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
    fail(join(key), "expected true or false, got " + describeNode(n), n);
  value = v;
}

void Reader::field(const char* key, std::string& value, const Check<std::string>& check,
                   const char*, bool required) {
  YAML::Node n = claim(key, required);
  if (!n) return;
  if (!n.IsScalar()) fail(join(key), "expected a text value, got " + describeNode(n), n);
  if (check) {
    const std::string why = check(n.Scalar());
    if (!why.empty()) fail(join(key), why + ", got '" + n.Scalar() + "'", n);
  }
  value = n.Scalar();
}

void Reader::names(const char* key, std::vector<std::string>& value, size_t count, const char*) {
  YAML::Node n = claim(key, false);
  if (!n) return;
  if (!n.IsSequence() || (count > 0 && n.size() != count)) {
    fail(join(key),
         "expected a list of " + (count > 0 ? std::to_string(count) + " " : std::string()) +
             "names, got " + describeNode(n),
         n);
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar() || n[i].Scalar().empty())
      fail(join(key) + "[" + std::to_string(i) + "]", "expected a name", n[i]);
    out.push_back(n[i].Scalar());
  }
  value = std::move(out);
}

void Reader::readNumbers(const char* key, double* out, size_t count, bool required) {
  YAML::Node n = claim(key, required);
  if (!n) return;
  if (!n.IsSequence() || n.size() != count)
    fail(join(key),
         "expected a list of " + std::to_string(count) + " numbers, got " + describeNode(n) +
             (n.IsSequence() ? " of " + std::to_string(n.size()) : ""),
         n);
  for (size_t i = 0; i < count; ++i) {
    bool ok = false;
    out[i] = toDouble(n[i], ok);
    if (!ok)
      fail(join(key) + "[" + std::to_string(i) + "]",
           "expected a number, got " + describeNode(n[i]), n[i]);
  }
}

void Reader::field(const char* key, Eigen::Vector3d& value, const Check<double>& each, const char*,
                   bool required) {
  std::array<double, 3> v{value.x(), value.y(), value.z()};
  readNumbers(key, v.data(), 3, required);
  for (size_t i = 0; i < 3 && each; ++i) {
    const std::string why = each(v[i]);
    if (!why.empty())
      fail(join(key) + "[" + std::to_string(i) + "]", why + ", got " + formatNumber(v[i]),
           node_[key]);
  }
  value = Eigen::Vector3d(v[0], v[1], v[2]);
}

void Reader::pose(const char* key, Eigen::Isometry3d& value, const char*, bool required) {
  YAML::Node n = claim(key, required);
  if (!n) return;
  expectMap(n, join(key));
  Reader sub(n, file_, join(key), base_dir_, overridden_);
  std::array<double, 3> xyz{}, rpy{};
  sub.readNumbers("xyz", xyz.data(), 3, true);
  sub.readNumbers("rpy", rpy.data(), 3, true);
  sub.finish();
  value = Eigen::Translation3d(xyz[0], xyz[1], xyz[2]) *
          Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX());
}

void Reader::finish() const {
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail(path_, "a key is not a name (a list or map as key)", kv.first);
    const std::string key = kv.first.as<std::string>();
    if (claimed_.count(key)) continue;
    std::string best;
    size_t best_distance = 3;
    for (const auto& known : claimed_) {
      const size_t d = editDistance(key, known);
      if (d < best_distance) best_distance = d, best = known;
    }
    std::string reason = "unknown key";
    if (!best.empty()) reason += " (did you mean '" + best + "'?)";
    fail(join(key), reason, kv.first);
  }
}

void Writer::comment(const char* doc) {
  if (doc && *doc) out_ << YAML::Comment(doc);
}

void Writer::field(const char* key, double& value, const Check<double>&, const char* doc, bool) {
  out_ << YAML::Key << key << YAML::Value << exactNumber(value);
  comment(doc);
}
void Writer::field(const char* key, int& value, const Check<int>&, const char* doc, bool) {
  out_ << YAML::Key << key << YAML::Value << value;
  comment(doc);
}
void Writer::field(const char* key, bool& value, const char* doc) {
  out_ << YAML::Key << key << YAML::Value << YAML::TrueFalseBool << value;
  comment(doc);
}
void Writer::field(const char* key, std::string& value, const Check<std::string>&, const char* doc,
                   bool) {
  out_ << YAML::Key << key << YAML::Value << value;
  comment(doc);
}
void Writer::names(const char* key, std::vector<std::string>& value, size_t, const char* doc) {
  out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& v : value) out_ << v;
  out_ << YAML::EndSeq;
  comment(doc);
}
void Writer::writeNumbers(const char* key, const double* values, size_t n, const char* doc) {
  out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (size_t i = 0; i < n; ++i) out_ << exactNumber(values[i]);
  out_ << YAML::EndSeq;
  comment(doc);
}
void Writer::field(const char* key, Eigen::Vector3d& value, const Check<double>&, const char* doc,
                   bool) {
  writeNumbers(key, value.data(), 3, doc);
}
void Writer::pose(const char* key, Eigen::Isometry3d& value, const char*, bool) {
  const Eigen::Vector3d t = value.translation();
  // Eigen's eulerAngles(2,1,0) gives yaw, pitch, roll for R = Rz Ry Rx.
  const Eigen::Vector3d ypr = value.rotation().eulerAngles(2, 1, 0);
  const double xyz[3] = {t.x(), t.y(), t.z()};
  const double rpy[3] = {ypr[2], ypr[1], ypr[0]};
  out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
  writeNumbers("xyz", xyz, 3, "m");
  writeNumbers("rpy", rpy, 3, "rad, R = Rz(yaw) Ry(pitch) Rx(roll)");
  out_ << YAML::EndMap;
}

YAML::Node parseYamlText(const std::string& text, const std::string& file_label) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file_label, "",
                      "not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
}

YAML::Node loadYamlFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  std::string content = text.str();
  // OpenCV FileStorage writes "%YAML:1.0", which is not a valid YAML 1.2 directive.
  if (content.rfind("%YAML:", 0) == 0) content = "#" + content;
  return parseYamlText(content, path.string());
}

// A YAML::Node is a handle to a shared tree: by value, as it writes into the tree it refers to.
// NOLINTNEXTLINE(performance-unnecessary-value-param)
void setKeyPath(YAML::Node root, const std::string& key_path, const std::string& value,
                const std::string& file) {
  if (key_path.empty()) throw ConfigError(file, "", "--set needs key=value");
  std::vector<std::string> parts;
  std::stringstream s(key_path);
  for (std::string part; std::getline(s, part, '.');) parts.push_back(part);
  YAML::Node node = root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool is_index = !p.empty() && p.find_first_not_of("0123456789") == std::string::npos;
    if (is_index) {
      const size_t index = std::stoul(p);
      if (!node.IsSequence() || index >= node.size())
        throw ConfigError(file, key_path, "no list item " + p + " to set");
      node.reset(node[index]);
    } else {
      node.reset(node[p]);
    }
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, key_path, "value '" + value + "' is not valid YAML: " + e.msg);
  }
  node[parts.back()] = parsed;
}

}  // namespace cellguard::config
