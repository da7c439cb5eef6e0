#pragma once

// hexapod-servo --identify JOINTS: opens the port, runs the experiment on each joint in
// turn (identify_run.h), fits the model (identify_fit.h) and writes the [servo] fragment
// (identify_report.h). Exit status 0 when every joint was identified, 1 when the bus or a
// servo failed, 2 for bad input.

#include "servo_driver/calibration.h"
#include "servo_driver/servo_options.h"

namespace hexapod::servo {

int RunIdentifyCommand(const Options& o, const RobotDescription& robot, const Calibration& cal);

}  // namespace hexapod::servo
