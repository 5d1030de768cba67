#pragma once
// Reading a config struct from YAML (internal to the library, shared by WbcConfig and
// NmpcConfig): a table of keys, each with the setter of one member, applied to a YAML map.
// Every error is a std::invalid_argument "<Config>: key '<key>': <what>" (keys of a nested
// section are named "section.key"), so that all configs fail alike on unknown keys, duplicate
// keys, keys that are not plain names, wrong node types and wrong vector lengths. yaml-cpp
// itself keeps every pair of a map with a repeated key and throws its own exception types on
// conversions, hence the checks here.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pedi {

/// Converts YAML values for the config named in every message ("WbcConfig", "NmpcConfig").
class YamlReader {
 public:
  explicit YamlReader(std::string config_name) : name_(std::move(config_name)) {}
  const std::string& configName() const { return name_; }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  double number(const YAML::Node& n, const std::string& key) const;
  /// An integer in [min, max] (written without a fractional part).
  int integer(const YAML::Node& n, const std::string& key, int min, int max) const;
  bool boolean(const YAML::Node& n, const std::string& key) const;
  std::string string(const YAML::Node& n, const std::string& key) const;
  /// One number for all three axes, or a list of three.
  Eigen::Vector3d vector3(const YAML::Node& n, const std::string& key) const;
  /// A list of numbers (its length is checked by the caller, who knows it).
  Eigen::VectorXd vector(const YAML::Node& n, const std::string& key) const;
  /// One of the names in `choices`.
  template <class Enum>
  Enum choice(const YAML::Node& n, const std::string& key,
              const std::vector<std::pair<std::string, Enum>>& choices) const {
    const std::string s = string(n, key);
    std::string names;
    for (const auto& [name, value] : choices) {
      if (name == s) return value;
      names += (names.empty() ? "" : ", ") + name;
    }
    fail(key, "expected one of " + names + ", got '" + s + "'");
  }

  /// Throws unless every key of `map` is a scalar that appears once (`prefix` names the map in
  /// the message; empty for the document).
  void checkKeys(const YAML::Node& map, const std::string& prefix) const;

  /// Parses a document. An empty document is an empty map; a document whose only top-level key
  /// is `section` is that section's map. Duplicate or non-scalar top-level keys throw.
  YAML::Node loadDocument(const std::string& text, const std::string& section) const;
  /// The text of a file; names the file when it cannot be read.
  std::string readFile(const std::string& path) const;

 private:
  std::string name_;
};

/// The keys of a config struct T and how each is set.
template <class T>
class YamlKeyTable {
 public:
  using Setter =
      std::function<void(const YamlReader&, T&, const YAML::Node&, const std::string& key)>;

  void add(const std::string& key, Setter set) { setters_[key] = std::move(set); }
  void number(const std::string& key, double T::*m) {
    add(key, [m](const YamlReader& r, T& c, const YAML::Node& n, const std::string& k) {
      c.*m = r.number(n, k);
    });
  }
  void integer(const std::string& key, int T::*m, int min, int max) {
    add(key, [m, min, max](const YamlReader& r, T& c, const YAML::Node& n, const std::string& k) {
      c.*m = r.integer(n, k, min, max);
    });
  }
  void boolean(const std::string& key, bool T::*m) {
    add(key, [m](const YamlReader& r, T& c, const YAML::Node& n, const std::string& k) {
      c.*m = r.boolean(n, k);
    });
  }
  void string(const std::string& key, std::string T::*m) {
    add(key, [m](const YamlReader& r, T& c, const YAML::Node& n, const std::string& k) {
      c.*m = r.string(n, k);
    });
  }
  void vector3(const std::string& key, Eigen::Vector3d T::*m) {
    add(key, [m](const YamlReader& r, T& c, const YAML::Node& n, const std::string& k) {
      c.*m = r.vector3(n, k);
    });
  }
  void vector(const std::string& key, Eigen::VectorXd T::*m) {
    add(key, [m](const YamlReader& r, T& c, const YAML::Node& n, const std::string& k) {
      c.*m = r.vector(n, k);
    });
  }
  template <class Enum>
  void choice(const std::string& key, Enum T::*m, std::vector<std::pair<std::string, Enum>> names) {
    add(key, [m, names = std::move(names)](const YamlReader& r, T& c, const YAML::Node& n,
                                           const std::string& k) { c.*m = r.choice(n, k, names); });
  }
  /// A nested map read into member `m` with its own table; its keys are named "key.subkey".
  template <class S>
  void section(const std::string& key, S T::*m, YamlKeyTable<S> table) {
    add(key, [m, table = std::move(table)](const YamlReader& r, T& c, const YAML::Node& n,
                                           const std::string& k) { table.apply(r, c.*m, n, k); });
  }
  /// A key that is refused with a message (e.g. "set at the top level").
  void refuse(const std::string& key, const std::string& why) {
    add(key, [why](const YamlReader& r, T&, const YAML::Node&, const std::string& k) {
      r.fail(k, why);
    });
  }

  /// Sets the members named in `map` (unknown keys throw); `prefix` names the section.
  void apply(const YamlReader& r, T& target, const YAML::Node& map,
             const std::string& prefix = "") const {
    if (map.IsNull()) return;
    if (!map.IsMap()) r.fail(prefix.empty() ? "<document>" : prefix, "expected a map of keys");
    r.checkKeys(map, prefix);
    for (const auto& kv : map) {
      const std::string& key = kv.first.Scalar();
      const std::string full = prefix.empty() ? key : prefix + "." + key;
      const auto it = setters_.find(key);
      if (it == setters_.end()) r.fail(full, "unknown key");
      it->second(r, target, kv.second, full);
    }
  }

 private:
  std::map<std::string, Setter> setters_;
};

}  // namespace pedi
