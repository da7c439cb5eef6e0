#pragma once

// Parameters of the simulator that are not part of the robot: physics stepping, contact
// model, sensor noise and the random seed. Read from the [sim] tables of a TOML file
// (sim_ode/config/sim.toml); every key is optional and falls back to the defaults below,
// which are the values measured and chosen in sim_ode/README.md.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "robot_model/description.h"

namespace hexapod::sim {

enum class Stepper { kStep, kQuickStep };

/// Noise model of one scalar or vector channel: reading = truth + bias + N(0, noise).
struct NoiseModel {
  double noise = 0;  // standard deviation, in the unit of the channel
  double bias = 0;   // constant offset, in the unit of the channel (every axis)
};

struct SimConfig {
  uint64_t seed = 1;  // seeds every random generator of the simulator

  // Physics.
  double physics_rate_hz = 100;      // fixed step = 1 / physics_rate_hz (sim_rate_study)
  Stepper stepper = Stepper::kStep;  // dWorldStep (exact LCP) or dWorldQuickStep (iterative)
  int quickstep_iterations = 50;     // only for kQuickStep
  double quickstep_sor = 1.3;        // only for kQuickStep (over-relaxation w)
  double erp = 0.2;                  // world error reduction parameter (joints)
  double cfm = 1e-9;                 // world constraint force mixing (joints), m/N-ish
  double contact_stiffness = 2.0e4;  // N/m per contact point (sets contact ERP/CFM)
  double contact_damping = 400;      // N s/m per contact point
  int max_contacts = 4;              // contact points per geom pair
  bool auto_disable = false;         // ODE's sleeping (off: a resting robot stays live)

  // Servo extras beyond the robot description.
  double torque_off_friction_nm = 0.02;  // holding friction of a servo with torque off, N m
  double joint_stop_margin_rad = 0.05;   // mechanical stop beyond each joint limit, rad

  // Sensors (units: accel m/s^2, gyro rad/s, orientation rad, compass rad, gps m).
  NoiseModel accel{0.015, 0.0};
  NoiseModel gyro{0.001, 0.0};
  NoiseModel orientation{0.002, 0.0};  // small random rotation about each axis
  NoiseModel compass{0.01, 0.0};       // heading noise; the field vector gets the same per axis
  NoiseModel gps_horizontal{0.02, 0.0};
  NoiseModel gps_vertical{0.04, 0.0};
  NoiseModel joint_position{0.0, 0.0};  // on top of the servo's 4096-tick quantisation
  NoiseModel joint_velocity{0.0, 0.0};
  NoiseModel joint_effort{0.0, 0.0};
  double gps_rate_hz = 10;  // fixes per second (a divisor of the control rate is rounded to)

  // Where the world origin is on Earth (GPS and compass). Default: RIT, Rochester NY.
  double origin_latitude_deg = 43.0845;
  double origin_longitude_deg = -77.6749;
  double origin_altitude_m = 160.0;
  double start_heading_rad = 0.0;            // yaw of the body's +x from world +x (east), + CCW
  double magnetic_inclination_rad = 1.1868;  // field dip below horizontal (68 deg at RIT)

  double physics_step_s() const { return 1.0 / physics_rate_hz; }
};

/// Parses the [sim] tables of a TOML text; `source` names it in error messages. Unknown keys
/// under [sim] are rejected (a typo must not silently fall back to a default).
/// Throws ConfigError naming the source, the key and the value.
SimConfig ParseSimConfig(std::string_view toml_text, std::string_view source);

/// Reads a sim config file. Throws ConfigError (also when the file cannot be read).
SimConfig LoadSimConfig(const std::string& path);

/// The sim config read when none is given: $HEXAPOD_SIM_CONFIG if set, else the shipped
/// share/hexapod/sim/sim.toml (sim_ode/config/sim.toml; robot_model/data_files.h).
std::string DefaultSimConfigPath();

/// Physics steps per control period (1 / gait.control_rate): physics_rate / control_rate
/// rounded to the nearest whole number, at least 1. The simulator then uses the step
/// period / N, so that a control period is exactly N steps.
int PhysicsStepsPerControlPeriod(const RobotDescription& robot, const SimConfig& config);

}  // namespace hexapod::sim
