#pragma once

// One joint's identification experiment on the bus: reads the servo's control table (its
// loop gains: what it runs, never overwritten here), enables torque where it stands, drives
// the plan's goals (write on change, read Present Position as fast as the bus answers, both
// time-stamped on the bus clock when the request arrived) and puts the joint back. No clock of
// its own: the bus's (ServoBus::NowUs), so an InMemoryBus runs it in a test.
//
// Safety: only this servo is written; every goal goes through the calibration's limits; the
// plan's span must fit on one side of the present position inside them, else nothing moves.
// At the end the goal returns to the start; torque is switched off again if it was off.

#include <string>

#include "servo_driver/bus_client.h"
#include "servo_driver/calibration.h"
#include "servo_driver/identify_fit.h"
#include "servo_driver/identify_plan.h"

namespace hexapod::servo::identify {

/// The position loop's settings read from a servo's control table.
struct TableGains {
  int p = 0, i = 0, d = 0, ff1 = 0, ff2 = 0;
  int pwm_limit = 0;
};

struct JointRun {
  uint8_t id = 0;
  TableGains table;
  Record record;
  double start_rad = 0;  // joint radians where it stood
  int direction = 0;     // +1 / -1: the side it moved to
  int failed = 0;        // transactions that got no good reply
  int64_t elapsed_us = 0;
};

/// Runs `plan` on joint `cal`. False with `*error` when the servo does not answer, reports a
/// hardware error, is not in position control, stands outside its limits or has no room
/// for the plan's span, or the bus fails (then the servo is left holding or as it was).
bool RunJoint(BusClient& client, ServoBus& bus, const JointCalibration& cal, const Plan& plan,
              JointRun* out, std::string* error);

/// The model to fit from: the description's servo for this joint, with the table's gains.
servo_model::Params StartParams(const RobotDescription& robot, int joint, const TableGains& t);

}  // namespace hexapod::servo::identify
