#include "robot_model/description.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "robot_model/data_files.h"
#include "robot_model/fnv1a.h"
#include "robot_model/toml_reader.h"

namespace hexapod {
double ServoDescription::ResolutionRad() const {
  return 2.0 * std::numbers::pi / ticks_per_revolution;
}

double RobotDescription::TotalMassKg() const {
  return body_mass_kg + kNumLegs * (coxa.mass_kg + femur.mass_kg + tibia.mass_kg);
}

double RobotDescription::MaxJointStepRad() const {
  return servo.no_load_speed_rad_s / gait.control_rate_hz;
}

RobotDescription::CommandedJoint RobotDescription::CheckCommandedJoint(int joint,
                                                                       double rad) const {
  constexpr double kRoundingRad = 1e-9;
  if (!std::isfinite(rad)) return CommandedJoint::kNonFinite;
  if (rad < joint_min_rad[joint % kJointsPerLeg] - kRoundingRad) return CommandedJoint::kBelowLimit;
  if (rad > joint_max_rad[joint % kJointsPerLeg] + kRoundingRad) return CommandedJoint::kAboveLimit;
  return CommandedJoint::kOk;
}

const char* CommandedJointProblem(RobotDescription::CommandedJoint check) {
  switch (check) {
    case RobotDescription::CommandedJoint::kOk:
      return "";
    case RobotDescription::CommandedJoint::kNonFinite:
      return "is not finite";
    case RobotDescription::CommandedJoint::kBelowLimit:
      return "is below its limit";
    case RobotDescription::CommandedJoint::kAboveLimit:
      return "is above its limit";
  }
  return "";
}

RobotDescription ParseRobotDescription(std::string_view toml_text, std::string_view source) {
  const TomlDocument doc = TomlDocument::Parse(toml_text, source);
  TomlReader r = doc.Root();
  RobotDescription d;
  d.source = std::string(source);
  d.name = r.String("name");
  for (int i = 0; i < 6; ++i) {
    std::string key = "geometry.L" + std::to_string(i + 1);
    // L6 (the foot offset) may be zero; every other link has length.
    d.link_m[i] = (i == 5) ? r.NonNegative(key) : r.Positive(key);
  }
  d.foot_radius_m = r.Positive("geometry.foot_radius");

  d.body_radius_m = r.Positive("body.radius");
  d.body_thickness_m = r.Positive("body.thickness");
  d.body_mass_kg = r.Positive("body.mass");
  d.body_inertia_kg_m2 = r.PositiveNumbers<3>("body.inertia");

  auto link = [&](const std::string& name) {
    LinkDescription l;
    l.mass_kg = r.Positive("links." + name + ".mass");
    l.radius_m = r.Positive("links." + name + ".radius");
    return l;
  };
  d.coxa = link("coxa");
  d.femur = link("femur");
  d.tibia = link("tibia");

  d.joint_min_rad = r.Numbers<3>("joints.min");
  d.joint_max_rad = r.Numbers<3>("joints.max");
  d.home_rad = r.Numbers<3>("joints.home");
  d.rest_rad = r.Numbers<3>("joints.rest");
  for (int j = 0; j < 3; ++j) {
    if (!(d.joint_min_rad[j] < d.joint_max_rad[j]))
      r.Fail("joints.min",
             "element " + std::to_string(j) + " (" + FormatConfigNumber(d.joint_min_rad[j]) +
                 ") must be below joints.max (" + FormatConfigNumber(d.joint_max_rad[j]) + ")");
    if (d.joint_min_rad[j] < -std::numbers::pi || d.joint_max_rad[j] > std::numbers::pi)
      r.Fail("joints.min", "limits must lie within [-pi, pi]");
    for (auto [key, pose] :
         {std::pair{"joints.home", &d.home_rad}, std::pair{"joints.rest", &d.rest_rad}}) {
      double v = (*pose)[j];
      if (v < d.joint_min_rad[j] || v > d.joint_max_rad[j])
        r.Fail(key, "element " + std::to_string(j) + " = " + FormatConfigNumber(v) +
                        " lies outside the joint limits");
    }
  }

  d.servo.model = r.String("servo.model");
  d.servo.stall_torque_nm = r.Positive("servo.stall_torque");
  d.servo.no_load_speed_rad_s = r.Positive("servo.no_load_speed");
  d.servo.ticks_per_revolution = static_cast<int>(r.Int("servo.ticks_per_revolution", 1, 1000000));
  d.servo.mass_kg = r.Positive("servo.mass");
  auto gain = [&](const char* key) { return static_cast<int>(r.Int(key, 0, 16383)); };
  d.servo.position_p_gain = gain("servo.position_p_gain");
  d.servo.position_i_gain = gain("servo.position_i_gain");
  d.servo.position_d_gain = gain("servo.position_d_gain");
  d.servo.feedforward_1st_gain = gain("servo.feedforward_1st_gain");
  d.servo.feedforward_2nd_gain = gain("servo.feedforward_2nd_gain");
  d.servo.pwm_limit = static_cast<int>(r.Int("servo.pwm_limit", 0, 885));
  d.servo.control_rate_hz = r.Positive("servo.control_rate");
  if (d.servo.control_rate_hz > 1e6) r.Fail("servo.control_rate", "must be <= 1e6 Hz");
  d.servo.backlash_rad = r.NonNegative("servo.backlash");
  if (d.servo.backlash_rad > 0.1) r.Fail("servo.backlash", "must be <= 0.1 rad");

  d.ground_friction = r.NonNegative("ground.friction");
  d.ground_restitution = r.NonNegative("ground.restitution");
  if (d.ground_restitution > 1) r.Fail("ground.restitution", "must be <= 1");

  static constexpr std::array<std::string_view, 3> kGaits = {"pair", "tripod", "wave"};
  d.gait.name = kGaits[r.Choice("gait.name", kGaits)];
  d.gait.stride_m = r.Positive("gait.stride");
  d.gait.foot_height_m = r.Positive("gait.foot_height");
  d.gait.k_max = static_cast<int>(r.Int("gait.k_max", 1, 1000000));
  d.gait.control_rate_hz = r.Positive("gait.control_rate");
  d.gait.stand_duration_s = r.Positive("gait.stand_duration");

  d.body_limit_translation_m = r.PositiveNumbers<3>("body_limits.translation");
  d.body_limit_rotation_rad = r.PositiveNumbers<3>("body_limits.rotation");
  r.RejectUnknownKeys();  // a typo ("kmax") must not fall back to a default silently
  return d;
}

RobotDescription LoadRobotDescription(const std::string& path) {
  return ParseRobotDescription(ReadConfigFile(path, "robot description"), path);
}

std::string DefaultConfigPath() { return DataFile("config/tigerbug.toml", "HEXAPOD_CONFIG"); }

int64_t FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return static_cast<int64_t>(Fnv1a(kFnv1aOffset, bytes));
}

}  // namespace hexapod
