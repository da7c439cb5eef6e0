#pragma once

// The gait controller walks the simulator over a terrain in lockstep, in one process (the
// messages of hexapod-sim --lockstep and hexapod-gait), and the run is measured against the
// simulator's ground truth: distance, tilt, falls, body and link contacts, foot slip, and how
// well touch-down by load agrees with the true contacts. Used by terrain_walking_test,
// contact_estimate_test and the terrain benchmark (sim_ode/bench/terrain_bench).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>

#include "gait_controller/controller.h"
#include "sim_ode/simulator.h"

namespace hexapod::sim {

struct TerrainWalkOptions {
  gait::Footing footing = gait::Footing::kBlind;
  gait::LevelMode level = gait::LevelMode::kOff;
  double foot_height_m = 0;                         // swing apex asked for, 0: the description's
  Eigen::Vector2d walk = Eigen::Vector2d::UnitX();  // direction, centre frame; at the stride
  double walk_from_s = 0.2;                         // neutral before: arms the controller
  double seconds = 15;                              // the whole run
  double stop_after_m = std::numeric_limits<double>::infinity();  // walked this far: stand
  double fall_tilt_rad = 0.35;  // a fall: the body touches the ground or tilts more
};

struct ContactAgreement {
  int touchdowns = 0, within_one = 0;  // true touch-downs, and those estimated within a tick
  int liftoffs = 0, lift_within_one = 0;
  int false_events = 0;  // estimated events with no true one within two ticks
};

struct TerrainWalk {
  double travelled_m = 0;   // body displacement along the walk direction, world xy, at the end
  double reached_m = 0;     // ... the most it reached
  double max_tilt_rad = 0;  // from the start of walking
  bool fell = false;
  int64_t fall_tick = -1;
  int64_t link_contact_steps = 0, body_contact_steps = 0;  // physics steps, whole run
  double max_slip_m = 0;  // largest slide of a foot in one contact (Truth::foot_slip_m)
  int64_t rejected = 0;   // commands the simulator refused
  int64_t swings = 0, search_ticks = 0;  // while walking; ticks waited or searched
  int64_t early_touchdowns = 0, blocked_touchdowns = 0, search_limits = 0;
  std::array<double, 2> steady_roll_pitch_worst{};  // |roll|, |pitch| over the last third
  double ground_height_m = 0;                       // the controller's, at the end
  ContactAgreement contact;                         // after the first second
  uint64_t truth_hash = 0;  // FNV-1a over every tick's body pose and feet: replay check
};

TerrainWalk WalkTerrain(const RobotDescription& robot, const Terrain& terrain,
                        const TerrainWalkOptions& options);

}  // namespace hexapod::sim
