#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "pedi/model/trb_params.hpp"
#include "pedi/wbc/wbc_config.hpp"

namespace pedi {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw std::invalid_argument("WbcConfig: key '" + key + "': " + what);
}

double readDouble(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(key, "expected a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + n.Scalar() + "'");
  }
}

Eigen::Vector3d readVec3(const YAML::Node& n, const std::string& key) {
  if (n.IsScalar()) {  // one number for all three axes
    return Eigen::Vector3d::Constant(readDouble(n, key));
  }
  if (!n.IsSequence() || n.size() != 3) fail(key, "expected a number or a list of 3 numbers");
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = readDouble(n[i], key);
  return v;
}

using Setter = std::function<void(WbcConfig&, const YAML::Node&, const std::string&)>;

std::map<std::string, Setter> setters() {
  std::map<std::string, Setter> s;
  auto vec = [&s](const char* key, Eigen::Vector3d WbcConfig::*m) {
    s[key] = [m](WbcConfig& c, const YAML::Node& n, const std::string& k) {
      c.*m = readVec3(n, k);
    };
  };
  auto num = [&s](const char* key, double WbcConfig::*m) {
    s[key] = [m](WbcConfig& c, const YAML::Node& n, const std::string& k) {
      c.*m = readDouble(n, k);
    };
  };
  vec("torso_point_in_base", &WbcConfig::torso_point_in_base);
  vec("kp_torso_position", &WbcConfig::kp_torso_position);
  vec("kd_torso_position", &WbcConfig::kd_torso_position);
  vec("kp_torso_orientation", &WbcConfig::kp_torso_orientation);
  vec("kd_torso_orientation", &WbcConfig::kd_torso_orientation);
  vec("kp_wheel_position", &WbcConfig::kp_wheel_position);
  vec("kd_wheel_position", &WbcConfig::kd_wheel_position);
  vec("kd_contact_velocity", &WbcConfig::kd_contact_velocity);
  vec("w_torso_position", &WbcConfig::w_torso_position);
  vec("w_torso_orientation", &WbcConfig::w_torso_orientation);
  vec("w_wheel_position", &WbcConfig::w_wheel_position);
  vec("w_wheel_position_swing", &WbcConfig::w_wheel_position_swing);
  vec("w_contact_velocity", &WbcConfig::w_contact_velocity);
  vec("w_force", &WbcConfig::w_force);
  num("wheel_radius_m", &WbcConfig::wheel_radius_m);
  num("w_torque", &WbcConfig::w_torque);
  num("w_joint_acceleration", &WbcConfig::w_joint_acceleration);
  num("friction_ground", &WbcConfig::friction_ground);
  num("friction_object", &WbcConfig::friction_object);
  num("normal_force_min_N", &WbcConfig::normal_force_min_N);
  num("normal_force_max_N", &WbcConfig::normal_force_max_N);
  num("torque_limit_scale", &WbcConfig::torque_limit_scale);
  num("fallback_joint_damping", &WbcConfig::fallback_joint_damping);
  s["base_frame"] = [](WbcConfig& c, const YAML::Node& n, const std::string& k) {
    if (!n.IsScalar()) fail(k, "expected a string");
    c.base_frame = n.Scalar();
  };
  s["wheel_frames"] = [](WbcConfig& c, const YAML::Node& n, const std::string& k) {
    if (!n.IsSequence() || n.size() != 2 || !n[0].IsScalar() || !n[1].IsScalar()) {
      fail(k, "expected a list of 2 frame names [left, right]");
    }
    c.wheel_frames = {n[0].Scalar(), n[1].Scalar()};
  };
  s["friction_pyramid_inscribed"] = [](WbcConfig& c, const YAML::Node& n, const std::string& k) {
    try {
      c.friction_pyramid_inscribed = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(k, "expected true or false");
    }
  };
  s["qp_warm_start"] = [](WbcConfig& c, const YAML::Node& n, const std::string& k) {
    try {
      c.qp_warm_start = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(k, "expected true or false");
    }
  };
  s["eliminate_dynamics"] = [](WbcConfig& c, const YAML::Node& n, const std::string& k) {
    try {
      c.eliminate_dynamics = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(k, "expected true or false");
    }
  };
  s["qp_max_iterations"] = [](WbcConfig& c, const YAML::Node& n, const std::string& k) {
    const double v = readDouble(n, k);
    if (v != std::floor(v) || v < 1 || v > 1e6) fail(k, "expected a positive integer");
    c.qp_max_iterations = static_cast<int>(v);
  };
  return s;
}

}  // namespace

WbcConfig WbcConfig::tron1() {
  WbcConfig c;
  c.torso_point_in_base = TrbParams::tron1().torso_com_in_base;
  return c;
}

WbcConfig WbcConfig::fromYamlString(const std::string& yaml) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string("WbcConfig: YAML parse error: ") + e.what());
  }
  WbcConfig c = tron1();
  if (root.IsNull()) return c;
  // Accept either the keys at top level or under a `wbc:` section.
  if (root.IsMap() && root["wbc"] && root.size() == 1) root = root["wbc"];
  if (!root.IsMap()) throw std::invalid_argument("WbcConfig: the YAML document is not a map");
  const auto table = setters();
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const auto it = table.find(key);
    if (it == table.end()) fail(key, "unknown key");
    it->second(c, kv.second, key);
  }
  c.validate();
  return c;
}

WbcConfig WbcConfig::fromYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("WbcConfig: cannot open '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return fromYamlString(ss.str());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + " (in " + path + ")");
  }
}

void WbcConfig::validate() const {
  auto nonneg = [](const Eigen::Vector3d& v, const char* key) {
    if (!v.allFinite() || (v.array() < 0.0).any()) fail(key, "must be finite and >= 0");
  };
  auto nonnegS = [](double v, const char* key) {
    if (!std::isfinite(v) || v < 0.0) fail(key, "must be finite and >= 0");
  };
  auto pos = [](double v, const char* key) {
    if (!std::isfinite(v) || !(v > 0.0)) fail(key, "must be finite and > 0");
  };
  if (!torso_point_in_base.allFinite()) fail("torso_point_in_base", "must be finite");
  nonneg(kp_torso_position, "kp_torso_position");
  nonneg(kd_torso_position, "kd_torso_position");
  nonneg(kp_torso_orientation, "kp_torso_orientation");
  nonneg(kd_torso_orientation, "kd_torso_orientation");
  nonneg(kp_wheel_position, "kp_wheel_position");
  nonneg(kd_wheel_position, "kd_wheel_position");
  nonneg(kd_contact_velocity, "kd_contact_velocity");
  nonneg(w_torso_position, "w_torso_position");
  nonneg(w_torso_orientation, "w_torso_orientation");
  nonneg(w_wheel_position, "w_wheel_position");
  nonneg(w_wheel_position_swing, "w_wheel_position_swing");
  nonneg(w_contact_velocity, "w_contact_velocity");
  nonneg(w_force, "w_force");
  pos(w_torque, "w_torque");
  pos(w_joint_acceleration, "w_joint_acceleration");
  pos(wheel_radius_m, "wheel_radius_m");
  pos(friction_ground, "friction_ground");
  pos(friction_object, "friction_object");
  nonnegS(normal_force_min_N, "normal_force_min_N");
  pos(normal_force_max_N, "normal_force_max_N");
  if (normal_force_max_N < normal_force_min_N) {
    fail("normal_force_max_N", "must be >= normal_force_min_N");
  }
  pos(torque_limit_scale, "torque_limit_scale");
  nonnegS(fallback_joint_damping, "fallback_joint_damping");
  if (qp_max_iterations < 1) fail("qp_max_iterations", "must be >= 1");
  if (base_frame.empty()) fail("base_frame", "must not be empty");
  if (wheel_frames[0].empty() || wheel_frames[1].empty()) fail("wheel_frames", "must not be empty");
}

}  // namespace pedi
