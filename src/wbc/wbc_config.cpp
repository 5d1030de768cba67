#include <cmath>
#include <stdexcept>
#include <string>

#include "common/yaml_reader.hpp"
#include "pedi/model/trb_params.hpp"
#include "pedi/wbc/wbc_config.hpp"

namespace pedi {

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw std::invalid_argument("WbcConfig: key '" + key + "': " + what);
}

YamlKeyTable<WbcConfig> keys() {
  YamlKeyTable<WbcConfig> t;
  t.string("base_frame", &WbcConfig::base_frame);
  t.add("wheel_frames",
        [](const YamlReader& r, WbcConfig& c, const YAML::Node& n, const std::string& k) {
          if (!n.IsSequence() || n.size() != 2)
            r.fail(k, "expected a list of 2 frame names [left, right]");
          c.wheel_frames = {r.string(n[0], k), r.string(n[1], k)};
        });
  t.number("wheel_radius_m", &WbcConfig::wheel_radius_m);
  t.vector3("torso_point_in_base", &WbcConfig::torso_point_in_base);
  t.vector3("kp_torso_position", &WbcConfig::kp_torso_position);
  t.vector3("kd_torso_position", &WbcConfig::kd_torso_position);
  t.vector3("kp_torso_orientation", &WbcConfig::kp_torso_orientation);
  t.vector3("kd_torso_orientation", &WbcConfig::kd_torso_orientation);
  t.vector3("kp_wheel_position", &WbcConfig::kp_wheel_position);
  t.vector3("kd_wheel_position", &WbcConfig::kd_wheel_position);
  t.vector3("kd_contact_velocity", &WbcConfig::kd_contact_velocity);
  t.vector3("w_torso_position", &WbcConfig::w_torso_position);
  t.vector3("w_torso_orientation", &WbcConfig::w_torso_orientation);
  t.vector3("w_wheel_position", &WbcConfig::w_wheel_position);
  t.vector3("w_wheel_position_swing", &WbcConfig::w_wheel_position_swing);
  t.vector3("w_contact_velocity", &WbcConfig::w_contact_velocity);
  t.vector3("w_force", &WbcConfig::w_force);
  t.number("w_torque", &WbcConfig::w_torque);
  t.number("w_joint_acceleration", &WbcConfig::w_joint_acceleration);
  t.number("friction_ground", &WbcConfig::friction_ground);
  t.number("friction_object", &WbcConfig::friction_object);
  t.boolean("friction_pyramid_inscribed", &WbcConfig::friction_pyramid_inscribed);
  t.number("normal_force_min_N", &WbcConfig::normal_force_min_N);
  t.number("normal_force_max_N", &WbcConfig::normal_force_max_N);
  t.number("torque_limit_scale", &WbcConfig::torque_limit_scale);
  t.boolean("eliminate_dynamics", &WbcConfig::eliminate_dynamics);
  t.integer("qp_max_iterations", &WbcConfig::qp_max_iterations, 1, WbcConfig::kMaxQpIterations);
  t.boolean("qp_warm_start", &WbcConfig::qp_warm_start);
  t.number("fallback_joint_damping", &WbcConfig::fallback_joint_damping);
  return t;
}

}  // namespace

WbcConfig WbcConfig::tron1() {
  WbcConfig c;
  c.torso_point_in_base = TrbParams::tron1().torso_com_in_base;
  return c;
}

WbcConfig WbcConfig::fromYamlString(const std::string& yaml) {
  const YamlReader reader("WbcConfig");
  WbcConfig c = tron1();
  keys().apply(reader, c, reader.loadDocument(yaml, "wbc"));
  c.validate();
  return c;
}

WbcConfig WbcConfig::fromYamlFile(const std::string& path) {
  const YamlReader reader("WbcConfig");
  const std::string text = reader.readFile(path);
  try {
    return fromYamlString(text);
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
  if (qp_max_iterations < 1 || qp_max_iterations > kMaxQpIterations)
    fail("qp_max_iterations", "must be in [1, " + std::to_string(kMaxQpIterations) + "]");
  if (base_frame.empty()) fail("base_frame", "must not be empty");
  if (wheel_frames[0].empty() || wheel_frames[1].empty()) fail("wheel_frames", "must not be empty");
  if (wheel_frames[0] == wheel_frames[1]) fail("wheel_frames", "the two wheels must differ");
  if (wheel_frames[0] == base_frame || wheel_frames[1] == base_frame)
    fail("wheel_frames", "a wheel frame must not be the base frame");
}

}  // namespace pedi
