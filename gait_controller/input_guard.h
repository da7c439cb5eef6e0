#pragma once

// The controller's input guard: what a teleop command, a joint measurement or an IMU sample
// must satisfy before the controller uses it, and the one sequence rule for every stream.
// Each check returns the reject reason ("teleop_non_finite", ...) or nothing. Pure.

#include <cstdint>
#include <optional>
#include <string>

#include "bus/int_arith.h"
#include "gait_controller/controller_config.h"
#include "gait_controller/controller_io.h"

namespace hexapod::gait {

/// Sequence numbers of one stream (a teleop sender, a joint-state source, the IMU): a message
/// must come after the last one, unless it is far behind it, which is a restarted sender (UDP
/// on one host never reorders that much).
class SequenceTracker {
 public:
  static constexpr int64_t kRestartGap = 1000;
  enum class Order { kNext, kOld, kRestarted };

  /// Where `seq` stands against the last one recorded (kNext when none is).
  Order Classify(int64_t seq) const {
    if (!seen_ || seq > last_) return Order::kNext;
    // A forged seq may be INT64_MIN: the distance, not last_ - seq.
    return bus::Distance(seq, last_) < static_cast<uint64_t>(kRestartGap) ? Order::kOld
                                                                          : Order::kRestarted;
  }
  void Record(int64_t seq) {
    seen_ = true;
    last_ = seq;
  }
  void Forget() { seen_ = false; }
  /// The last seq recorded, -1 when none.
  int64_t last() const { return seen_ ? last_ : -1; }

 private:
  bool seen_ = false;
  int64_t last_ = 0;
};

/// A teleop command's values: sender, seq, finite and sane numbers, a known gait and mode.
std::optional<std::string> TeleopProblem(const TeleopInput& m, const ControllerConfig& config);
/// A joint measurement's source and the values of its valid joints (finite, |angle| <= 2 pi).
/// Whether every joint is valid is checked after the sequence (joint_state_incomplete).
std::optional<std::string> JointMeasurementProblem(const JointMeasurement& m);
/// An IMU sample's values: finite, a unit quaternion within 0.1.
std::optional<std::string> ImuProblem(const ImuMeasurement& m);

}  // namespace hexapod::gait
