// URDF document checks before urdfdom: raw-text scan, then numeric attributes via tinyxml2.
#include "rbd/urdf_document_checks.hpp"

#include <sys/stat.h>
#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "pedi/rbd/urdf_limits.hpp"

namespace pedi::rbd::detail {

namespace {

[[noreturn]] void refuse(const std::string& what) { throw std::invalid_argument("URDF: " + what); }

std::string quoted(std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string s(text.substr(0, kShown));
  if (text.size() > kShown) s += "...";
  return "\"" + s + "\"";
}

std::string lineOf(const std::string& xml, std::size_t at) {
  return std::to_string(1 + std::count(xml.begin(), xml.begin() + static_cast<long>(at), '\n'));
}

// One pass over the raw text: element nesting depth and DOCTYPE, so that neither reaches the
// XML parser. Comments, CDATA, processing instructions and quoted attribute values are skipped;
// a construct left open ends the scan (the XML parser then reports it).
void scanText(const std::string& xml) {
  const std::size_t n = xml.size();
  int depth = 0;
  auto skipTo = [&](std::size_t from, const char* end) {
    const std::size_t at = xml.find(end, from);
    return at == std::string::npos ? n : at + std::strlen(end);
  };
  for (std::size_t i = 0; i < n;) {
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skipTo(i + 4, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skipTo(i + 9, "]]>");
    } else if (xml.compare(i, 2, "<?") == 0) {
      i = skipTo(i + 2, "?>");
    } else if (xml.compare(i, 9, "<!DOCTYPE") == 0) {
      refuse("line " + lineOf(xml, i) +
             ": <!DOCTYPE> is not supported (no DTD or entity expansion); remove the "
             "declaration");
    } else if (xml.compare(i, 2, "<!") == 0) {
      i = skipTo(i + 2, ">");
    } else {
      // A start, end or empty-element tag: find its '>' outside quoted attribute values.
      const bool closing = i + 1 < n && xml[i + 1] == '/';
      std::size_t j = i + 1;
      char quote = 0;
      for (; j < n; ++j) {
        const char d = xml[j];
        if (quote) {
          if (d == quote) quote = 0;
        } else if (d == '"' || d == '\'') {
          quote = d;
        } else if (d == '>') {
          break;
        }
      }
      if (j >= n) return;
      if (closing) {
        --depth;
      } else if (xml[j - 1] != '/' && ++depth > urdf_limits::kMaxElementDepth) {
        refuse("line " + lineOf(xml, i) + ": elements nested deeper than " +
               std::to_string(urdf_limits::kMaxElementDepth) + " levels");
      }
      i = j + 1;
    }
  }
}

// A number as urdfdom reads one, and finite: optional sign, decimal digits, optional fraction
// and exponent; no hex, inf, nan, locale commas or surrounding characters.
bool parseFinite(std::string_view token, double& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [end, ec] = std::from_chars(first, last, out, std::chars_format::general);
  return ec == std::errc() && end == last && std::isfinite(out);
}

// Numeric attributes urdfdom reads: element, attribute, number of values, allowed range.
struct NumericAttribute {
  const char* element;
  const char* attribute;
  int count;
  double min, max;
};
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kL = urdf_limits::kMaxLength_m;
constexpr double kA = urdf_limits::kMaxAngle_rad;
constexpr double kI = urdf_limits::kMaxInertia_kgm2;
constexpr NumericAttribute kNumericAttributes[] = {
    {"origin", "xyz", 3, -kL, kL},
    {"origin", "rpy", 3, -kA, kA},
    {"mass", "value", 1, 0.0, urdf_limits::kMaxMass_kg},
    {"inertia", "ixx", 1, -kI, kI},
    {"inertia", "ixy", 1, -kI, kI},
    {"inertia", "ixz", 1, -kI, kI},
    {"inertia", "iyy", 1, -kI, kI},
    {"inertia", "iyz", 1, -kI, kI},
    {"inertia", "izz", 1, -kI, kI},
    {"axis", "xyz", 3, -kInf, kInf},
    {"limit", "lower", 1, -kInf, kInf},
    {"limit", "upper", 1, -kInf, kInf},
    {"limit", "effort", 1, 0.0, kInf},
    {"limit", "velocity", 1, 0.0, kInf},
    {"box", "size", 3, 0.0, kL},
    {"cylinder", "radius", 1, 0.0, kL},
    {"cylinder", "length", 1, 0.0, kL},
    {"sphere", "radius", 1, 0.0, kL},
    {"mesh", "scale", 3, -kInf, kInf},
    {"color", "rgba", 4, -kInf, kInf},
    {"dynamics", "damping", 1, -kInf, kInf},
    {"dynamics", "friction", 1, -kInf, kInf},
    {"safety_controller", "soft_lower_limit", 1, -kInf, kInf},
    {"safety_controller", "soft_upper_limit", 1, -kInf, kInf},
    {"safety_controller", "k_position", 1, -kInf, kInf},
    {"safety_controller", "k_velocity", 1, -kInf, kInf},
    {"calibration", "rising", 1, -kInf, kInf},
    {"calibration", "falling", 1, -kInf, kInf},
    {"mimic", "multiplier", 1, -kInf, kInf},
    {"mimic", "offset", 1, -kInf, kInf},
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

// Empty when `text` holds a.count finite numbers in [a.min, a.max] separated by spaces
// (urdfdom splits vectors on ' ' only); otherwise why not.
std::string numbersProblem(std::string_view text, const NumericAttribute& a) {
  int found = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    std::size_t j = text.find(' ', i);
    if (j == std::string_view::npos) j = text.size();
    const std::string_view token = text.substr(i, j - i);
    double value = 0.0;
    if (!parseFinite(token, value)) return quoted(token) + " is not a finite decimal number";
    if (value < a.min || value > a.max)
      return quoted(token) + " is outside [" + fmt(a.min) + ", " + fmt(a.max) + "]";
    ++found;
    i = j;
  }
  if (found != a.count)
    return quoted(text) + " holds " + std::to_string(found) + " number" + (found == 1 ? "" : "s") +
           ", expected " + std::to_string(a.count);
  return {};
}

// Checks the numeric attributes of every element below `owner` (a <link> or <joint>).
void checkNumbers(const tinyxml2::XMLElement& owner, const std::string& who) {
  struct Item {
    const tinyxml2::XMLElement* element;
    std::string path;  // "<inertial><mass>"
  };
  std::vector<Item> stack;
  for (const auto* e = owner.FirstChildElement(); e; e = e->NextSiblingElement())
    stack.push_back({e, std::string("<") + e->Name() + ">"});
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const char* name = item.element->Name();
    for (const auto& a : kNumericAttributes) {
      if (std::strcmp(a.element, name) != 0) continue;
      const char* value = item.element->Attribute(a.attribute);
      if (!value) continue;  // urdfdom reports missing required attributes itself
      const std::string why = numbersProblem(value, a);
      if (!why.empty()) refuse(who + ": " + item.path + " attribute '" + a.attribute + "' " + why);
    }
    for (const auto* c = item.element->FirstChildElement(); c; c = c->NextSiblingElement())
      stack.push_back({c, item.path + "<" + c->Name() + ">"});
  }
}

// Refuses a link with two parent joints and a cycle of joints: urdfdom links its tree with
// shared pointers, so a cycle would also never be freed.
void checkJointGraph(const tinyxml2::XMLElement& robot) {
  std::map<std::string, std::pair<std::string, std::string>> parent_of;  // child: joint, parent
  for (const auto* j = robot.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const auto* parent = j->FirstChildElement("parent");
    const auto* child = j->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (!parent_link || !child_link) continue;  // urdfdom names what is missing
    const char* name = j->Attribute("name");
    const std::string jname = name ? name : "";
    const auto [it, inserted] = parent_of.emplace(child_link, std::make_pair(jname, parent_link));
    if (!inserted)
      refuse("link '" + std::string(child_link) + "' is the child of two joints ('" +
             it->second.first + "' and '" + jname + "'): kinematic loops are not supported");
  }
  // Walk up from every link; meeting the walk's own start again is a cycle.
  std::map<std::string, int> state;  // 1: on the current walk, 2: leads to a root
  for (const auto& entry : parent_of) {
    std::vector<const std::string*> walk;
    const std::string* link = &entry.first;
    while (true) {
      int& s = state[*link];
      if (s == 2) break;
      if (s == 1)
        refuse("joints form a cycle through link '" + *link + "' (joint '" +
               parent_of.at(*link).first + "'): kinematic loops are not supported");
      s = 1;
      walk.push_back(link);
      const auto up = parent_of.find(*link);
      if (up == parent_of.end()) break;
      link = &up->second.second;
    }
    for (const std::string* l : walk) state[*l] = 2;
  }
}

std::string ownerName(const tinyxml2::XMLElement& e, const char* kind) {
  const char* name = e.Attribute("name");
  return std::string(kind) + " '" + (name ? name : "") + "'";
}

}  // namespace

std::string readUrdfFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) refuse("cannot open file '" + path + "'");
  if (!S_ISREG(st.st_mode)) refuse("'" + path + "' is not a regular file");
  const auto size = static_cast<unsigned long long>(st.st_size);
  if (size > urdf_limits::kMaxBytes)
    refuse("file '" + path + "' has " + std::to_string(size) + " bytes, over the limit of " +
           std::to_string(urdf_limits::kMaxBytes));
  std::ifstream f(path, std::ios::binary);
  if (!f) refuse("cannot open file '" + path + "'");
  // One byte more than stat() said, to notice a file that grows while it is read.
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  f.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(f.gcount()));
  if (text.size() > size) refuse("file '" + path + "' grew while it was read");
  return text;
}

void checkUrdfDocument(const std::string& xml) {
  if (xml.size() > urdf_limits::kMaxBytes)
    refuse("document has " + std::to_string(xml.size()) + " bytes, over the limit of " +
           std::to_string(urdf_limits::kMaxBytes));
  if (xml.find('\0') != std::string::npos) refuse("document contains a NUL character");
  scanText(xml);

  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    refuse(std::string("not well-formed XML: ") + doc.ErrorStr());
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) refuse("no <robot> element at the top level");
  if (robot->NextSiblingElement("robot")) refuse("more than one <robot> element");
  int links = 0, joints = 0;
  for (const auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::strcmp(e->Name(), "link") == 0) {
      if (++links > urdf_limits::kMaxLinks)
        refuse("more than " + std::to_string(urdf_limits::kMaxLinks) + " <link> elements");
      checkNumbers(*e, ownerName(*e, "link"));
    } else if (std::strcmp(e->Name(), "joint") == 0) {
      if (++joints > urdf_limits::kMaxLinks)
        refuse("more than " + std::to_string(urdf_limits::kMaxLinks) + " <joint> elements");
      checkNumbers(*e, ownerName(*e, "joint"));
    } else if (std::strcmp(e->Name(), "material") == 0) {
      checkNumbers(*e, ownerName(*e, "material"));
    }
  }
  checkJointGraph(*robot);
}

}  // namespace pedi::rbd::detail
