#include "sim_ode/sim_config.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "robot_model/data_files.h"
#include "robot_model/toml_reader.h"

namespace hexapod::sim {

SimConfig ParseSimConfig(std::string_view toml_text, std::string_view source) {
  using Interval = TomlReader::Interval;
  const TomlDocument doc = TomlDocument::Parse(toml_text, source);
  SimConfig c;
  TomlReader sim = doc.Root().Table("sim");  // no [sim] table: all defaults
  c.seed = static_cast<uint64_t>(sim.IntOr("seed", 0, INT64_MAX, static_cast<int64_t>(c.seed)));

  {
    TomlReader r = sim.Table("physics");
    c.physics_rate_hz = r.InRangeOr("rate", 10, 100000, c.physics_rate_hz);
    // In the order of enum Stepper.
    static constexpr std::array<std::string_view, 2> kSteppers = {"step", "quickstep"};
    c.stepper =
        static_cast<Stepper>(r.ChoiceOr("stepper", kSteppers, static_cast<size_t>(c.stepper)));
    c.quickstep_iterations =
        static_cast<int>(r.IntOr("quickstep_iterations", 1, 100000, c.quickstep_iterations));
    c.quickstep_sor = r.InRangeOr("quickstep_sor", 0, 2, c.quickstep_sor, Interval::kOpenBelow);
    c.erp = r.InRangeOr("erp", 0, 1, c.erp);
    c.cfm = r.InRangeOr("cfm", 0, 1, c.cfm);
    c.auto_disable = r.BoolOr("auto_disable", c.auto_disable);
    r.RejectUnknownKeys();
  }
  {
    TomlReader r = sim.Table("contact");
    c.contact_stiffness =
        r.InRangeOr("stiffness", 0, 1e12, c.contact_stiffness, Interval::kOpenBelow);
    c.contact_damping = r.InRangeOr("damping", 0, 1e9, c.contact_damping);
    c.max_contacts = static_cast<int>(r.IntOr("max_contacts", 1, 64, c.max_contacts));
    r.RejectUnknownKeys();
  }
  {
    TomlReader r = sim.Table("servo");
    c.torque_off_friction_nm = r.InRangeOr("torque_off_friction", 0, 100, c.torque_off_friction_nm);
    c.joint_stop_margin_rad = r.InRangeOr("joint_stop_margin", 0, 1, c.joint_stop_margin_rad);
    r.RejectUnknownKeys();
  }
  {
    TomlReader sensors = sim.Table("sensors");
    auto noise = [&](std::string_view key, NoiseModel* out) {
      TomlReader r = sensors.Table(key);
      out->noise = r.InRangeOr("noise", 0, 1e6, out->noise);
      out->bias = r.InRangeOr("bias", -1e6, 1e6, out->bias);
      r.RejectUnknownKeys();
    };
    noise("accel", &c.accel);
    noise("gyro", &c.gyro);
    noise("orientation", &c.orientation);
    noise("compass", &c.compass);
    noise("gps_horizontal", &c.gps_horizontal);
    noise("gps_vertical", &c.gps_vertical);
    noise("joint_position", &c.joint_position);
    noise("joint_velocity", &c.joint_velocity);
    noise("joint_effort", &c.joint_effort);
    c.gps_rate_hz = sensors.InRangeOr("gps_rate", 0, 1e6, c.gps_rate_hz, Interval::kOpenBelow);
    sensors.RejectUnknownKeys();
  }
  {
    TomlReader r = sim.Table("world");
    c.origin_latitude_deg = r.InRangeOr("origin_latitude", -89.9, 89.9, c.origin_latitude_deg);
    c.origin_longitude_deg = r.InRangeOr("origin_longitude", -180, 180, c.origin_longitude_deg);
    c.origin_altitude_m = r.InRangeOr("origin_altitude", -1000, 10000, c.origin_altitude_m);
    c.start_heading_rad = r.InRangeOr("start_heading", -10, 10, c.start_heading_rad);
    c.magnetic_inclination_rad = r.InRangeOr("magnetic_inclination", -1.5707963267948966,
                                             1.5707963267948966, c.magnetic_inclination_rad);
    r.RejectUnknownKeys();
  }
  sim.RejectUnknownKeys();
  return c;
}

SimConfig LoadSimConfig(const std::string& path) {
  return ParseSimConfig(ReadConfigFile(path, "sim config"), path);
}

std::string DefaultSimConfigPath() { return DataFile("sim/sim.toml", "HEXAPOD_SIM_CONFIG"); }

int PhysicsStepsPerControlPeriod(const RobotDescription& robot, const SimConfig& config) {
  const double ratio = config.physics_rate_hz / robot.gait.control_rate_hz;
  if (!(ratio < 1e6))
    throw ConfigError("sim.physics.rate / gait.control_rate is too large: " +
                      FormatConfigNumber(ratio));
  return std::max(1, static_cast<int>(std::lround(ratio)));
}

}  // namespace hexapod::sim
