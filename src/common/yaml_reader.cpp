#include "common/yaml_reader.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace pedi {

void YamlReader::fail(const std::string& key, const std::string& what) const {
  throw std::invalid_argument(name_ + ": key '" + key + "': " + what);
}

double YamlReader::number(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(key, "expected a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + n.Scalar() + "'");
  }
}

int YamlReader::integer(const YAML::Node& n, const std::string& key, int min, int max) const {
  const double v = number(n, key);
  if (v != std::floor(v) || v < min || v > max) {
    fail(key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return static_cast<int>(v);
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(key, "expected true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false, got '" + n.Scalar() + "'");
  }
}

std::string YamlReader::string(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

Eigen::Vector3d YamlReader::vector3(const YAML::Node& n, const std::string& key) const {
  if (n.IsScalar()) return Eigen::Vector3d::Constant(number(n, key));
  if (!n.IsSequence() || n.size() != 3) fail(key, "expected a number or a list of 3 numbers");
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = number(n[i], key);
  return v;
}

Eigen::VectorXd YamlReader::vector(const YAML::Node& n, const std::string& key) const {
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(n.size()));
  for (std::size_t i = 0; i < n.size(); ++i) v[static_cast<Eigen::Index>(i)] = number(n[i], key);
  return v;
}

void YamlReader::checkKeys(const YAML::Node& map, const std::string& prefix) const {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const YAML::Mark mark = kv.first.Mark();
    const std::string where = " (line " + std::to_string(mark.line + 1) + ")";
    if (!kv.first.IsScalar()) {
      fail(prefix.empty() ? "<document>" : prefix, "a key is a list or map, not a name" + where);
    }
    const std::string& key = kv.first.Scalar();
    const std::string full = prefix.empty() ? key : prefix + "." + key;
    if (!seen.insert(key).second) fail(full, "duplicate key" + where);
  }
}

YAML::Node YamlReader::loadDocument(const std::string& text, const std::string& section) const {
  YAML::Node parsed;
  try {
    parsed = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(name_ + ": YAML parse error: " + e.what());
  }
  const YAML::Node& root = parsed;  // const: looking `section` up must not add it
  if (root.IsMap()) checkKeys(root, "");
  const YAML::Node map = root.IsMap() && root.size() == 1 && root[section] ? root[section] : root;
  if (!map.IsNull() && !map.IsMap()) {
    throw std::invalid_argument(name_ + ": the YAML document is not a map");
  }
  return map;
}

std::string YamlReader::readFile(const std::string& path) const {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(name_ + ": cannot open '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace pedi
