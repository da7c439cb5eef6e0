#pragma once

// The simulator process's publisher: numbers and publishes what the simulator observed each
// tick (joint state, IMU, ground truth, GPS), its command counters and refusals on
// HEXAPOD_SIM_STATUS once a second of sim time, and its settings (terrain, sim config) on
// HEXAPOD_SIM_SETTINGS at start and once a second. All on one robot's channels.

#include <lcm/lcm-cpp.hpp>

#include "bus/command_gate.h"
#include "bus/publisher.h"
#include "bus/robot_channels.h"
#include "hexapod/gps_t.hpp"
#include "hexapod/imu_t.hpp"
#include "hexapod/joint_state_t.hpp"
#include "hexapod/sim_settings_t.hpp"
#include "hexapod/sim_status_t.hpp"
#include "hexapod/sim_truth_t.hpp"
#include "sim_ode/simulator.h"
#include "sim_ode/summary.h"

namespace hexapod::sim {

// Numbers and publishes what the simulator observed each tick, and its command counters
// once a second of sim time.
class SimPublisher {
 public:
  SimPublisher(lcm::LCM& lcm, const bus::RobotChannels& ch)
      : states_(lcm, ch(channels::kJointState)),
        imu_(lcm, ch(channels::kImu)),
        truth_(lcm, ch(channels::kSimTruth)),
        gps_(lcm, ch(channels::kGps)),
        status_(lcm, ch(channels::kSimStatus)),
        settings_(lcm, ch(channels::kSimSettings)) {}
  void Publish(const Observation& o);
  void PublishStatus(const Simulator& sim, const RunInfo& run, const bus::CommandGate& gate);
  /// `settings` (terrain, sim config, seed) stamped with the simulator's time and tick.
  void PublishSettings(const Simulator& sim, sim_settings_t settings);

 private:
  bus::NumberedPublisher<joint_state_t> states_;
  bus::NumberedPublisher<imu_t> imu_;
  bus::NumberedPublisher<sim_truth_t> truth_;
  bus::NumberedPublisher<gps_t> gps_;
  bus::NumberedPublisher<sim_status_t> status_;
  bus::NumberedPublisher<sim_settings_t> settings_;
};

}  // namespace hexapod::sim
