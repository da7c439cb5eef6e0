#include "gait_controller/controller.h"

#include <algorithm>
#include <cmath>

#include "robot_model/attitude.h"

namespace hexapod::gait {
namespace {

double MaxJointDifference(const LegJointArray& a, const LegJointArray& b) {
  double m = 0;
  for (int i = 0; i < kNumLegs; ++i) m = std::max(m, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return m;
}

}  // namespace

Controller::Controller(const RobotDescription& robot, const ControllerConfig& config)
    : robot_(robot),
      config_(config),
      core_((config.Validate(), robot), config.core),
      leveller_(config.levelling, 1.0 / config.core.control_rate_hz,
                {robot.body_limit_rotation_rad[0], robot.body_limit_rotation_rad[1]}),
      contacts_(core_.kinematics(), config.contact),
      legs_(config.legs) {
  robot_.gait.control_rate_hz = config_.core.control_rate_hz;
  max_step_rad_ = robot_.MaxJointStepRad();
  last_cmd_ = core_.joints();
  reason_ = "waiting for a joint state";
}

int64_t Controller::reject_total() const {
  int64_t n = 0;
  for (const auto& [k, v] : rejects_) n += v;
  return n;
}

void Controller::CountReject(const std::string& reason) { ++rejects_[reason]; }

void Controller::OnJointCommandHeard(int64_t controller_id) {
  if (controller_id == config_.controller_id) return;
  other_controller_id_ = controller_id;
  ++other_controller_commands_;
}

void Controller::ReleaseLock() {
  holder_.clear();
  holder_seq_.Forget();
  have_command_ = false;
  armed_ = false;
}

void Controller::OnTeleop(const TeleopInput& m) {
  if (const auto problem = TeleopProblem(m, config_)) {
    ++rejects_[*problem];
    return;
  }
  const bool other = !holder_.empty() && m.sender != holder_;
  if (m.mode_request == static_cast<int8_t>(ModeRequest::kEstop)) {
    // Anyone may stop the robot; only the lock holder may clear it.
    if (!estop_) estop_by_ = m.sender;
    estop_ = true;
    if (other) {
      recorded_ = m;
      have_recorded_ = true;
      new_teleop_ = true;
      return;
    }
  }
  if (other) {
    ++rejects_["teleop_other_sender"];
    return;
  }
  if (holder_.empty()) {
    holder_ = m.sender;
    holder_seq_.Forget();
    armed_ = false;
    released_ = false;
  }
  switch (holder_seq_.Classify(m.seq)) {
    case SequenceTracker::Order::kOld:
      ++rejects_["teleop_old_seq"];
      return;
    case SequenceTracker::Order::kRestarted:
      armed_ = false;  // a restarted sender: ask for a neutral command again
      break;
    case SequenceTracker::Order::kNext:
      break;
  }
  holder_seq_.Record(m.seq);
  active_ = m;
  have_command_ = true;
  deadman_fired_ = false;
  recorded_ = m;
  have_recorded_ = true;
  new_teleop_ = true;
  if (MotionOf(m).IsNeutral()) armed_ = true;
  if (m.mode_request == static_cast<int8_t>(ModeRequest::kReset) && estop_) reset_requested_ = true;
  if (m.mode_request == static_cast<int8_t>(ModeRequest::kReset)) legs_reset_requested_ = true;
  if (m.mode_request == static_cast<int8_t>(ModeRequest::kRelease)) {
    ReleaseLock();
    released_ = true;
  }
}

void Controller::OnJointState(const JointMeasurement& m) {
  if (const auto problem = JointMeasurementProblem(m)) {
    ++rejects_[*problem];
    return;
  }
  SourceState& source = m.source == static_cast<int8_t>(JointSource::kHardware) ? hw_ : sim_;
  if (source.seq.Classify(m.seq) == SequenceTracker::Order::kOld) {
    ++rejects_["joint_state_old_seq"];
    return;
  }
  source.seq.Record(m.seq);
  source.position = m.position;
  source.valid = m.valid;
  source.observed_tick = last_tick_ + 1;
  source.observed_seq = m.seq;
  // Feet on the ground from the loads: the robot's, when it has one beside a simulator.
  if (&source == &hw_ || !hw_.ObservedAt(last_tick_ + 1))
    contacts_.Update(m.position, m.effort, m.valid);
  if (!std::all_of(m.valid.begin(), m.valid.end(), [](bool v) { return v; })) {
    ++rejects_["joint_state_incomplete"];
    // Touch-down confirmation goes on when only failed legs are missing.
    for (int j = 0; j < kNumJoints; ++j)
      if (!m.valid[j] && !legs_.failed()[j / kJointsPerLeg]) return;
    for (int j = 0; j < kNumJoints; ++j)
      if (m.valid[j]) source.q[j / kJointsPerLeg][j % kJointsPerLeg] = m.position[j];
    source.seen_tick = last_tick_ + 1;
    return;
  }
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < 3; ++j) measured_[i][j] = m.position[JointIndex(i, j)];
  have_state_ = true;
  state_seen_tick_ = last_tick_ + 1;
  source.q = measured_;
  source.seen_tick = state_seen_tick_;
}

void Controller::OnImu(const ImuMeasurement& m) {
  if (const auto problem = ImuProblem(m)) {
    ++rejects_[*problem];
    return;
  }
  if (imu_seq_.Classify(m.seq) == SequenceTracker::Order::kOld) {
    ++rejects_["imu_old_seq"];
    return;
  }
  imu_seq_.Record(m.seq);
  const std::array<double, 3> rpy = RollPitchYaw(m.orientation.data());
  imu_attitude_ = {rpy[0], rpy[1]};
  imu_seen_tick_ = last_tick_ + 1;
  imu_new_ = true;
}

void Controller::Level(int64_t tick) {
  if (core_.mode() != Mode::kStanding) {
    leveller_.Reset();
    core_.SetLevelling(Eigen::Vector2d::Zero());
    return;
  }
  if (leveller_.config().mode == LevelMode::kOff) {
    // Parallel to the feet on the ground: with blind footing they stand on the plane the gait
    // put them on, which the body is parallel to already; with adaptive footing on the plane
    // through where they touched.
    const bool adaptive = config_.core.footing == Footing::kAdaptive;
    core_.SetLevelling(adaptive ? core_.GroundPlaneAttitude() : Eigen::Vector2d::Zero());
    return;
  }
  // Each sample is used once; between samples, and once they are stale (counted), the
  // correction holds.
  const bool stale =
      imu_seen_tick_ < 0 || tick - imu_seen_tick_ > leveller_.config().imu_timeout_ticks;
  const BodyOffset& offset = core_.body_offset();
  RollPitch c = leveller_.correction();
  if (imu_new_) {
    c = leveller_.Step(imu_attitude_, {offset[3], offset[4]});
  } else if (stale) {
    c = leveller_.Step(std::nullopt, {offset[3], offset[4]});
  }
  imu_new_ = false;
  core_.SetLevelling(Eigen::Vector2d(c[0], c[1]));
}

MotionCommand Controller::MotionOf(const TeleopInput& m) {
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(m.walk_m[0], m.walk_m[1]);
  c.yaw_rate = m.yaw_rate_rad_s;
  c.body_velocity =
      Eigen::Vector3d(m.body_velocity_m_s[0], m.body_velocity_m_s[1], m.body_velocity_m_s[2]);
  c.body_rate = Eigen::Vector3d(m.body_rate_rad_s[0], m.body_rate_rad_s[1], m.body_rate_rad_s[2]);
  return c;
}

void Controller::Start(const LegJointArray& q) {
  LegJointArray home;
  for (int i = 0; i < kNumLegs; ++i)
    home[i] = JointVector(robot_.home_rad[0], robot_.home_rad[1], robot_.home_rad[2]);
  const bool standing = MaxJointDifference(q, home) <= config_.standing_tolerance_rad;
  core_.Reset(q, standing ? Mode::kStanding : Mode::kResting);
  last_cmd_ = core_.joints();
  started_ = true;
  if (config_.auto_stand) core_.RequestStand();
}

JointTargets Controller::Tick(int64_t tick, int64_t utime, int64_t state_tick) {
  if (first_tick_ < 0) first_tick_ = tick;
  last_tick_ = tick;
  last_utime_ = utime;
  if (new_teleop_) {
    teleop_tick_ = tick;
    new_teleop_ = false;
  }

  JointTargets out;
  out.utime = utime;
  out.controller_id = config_.controller_id;
  out.tick = tick;
  out.period_s = 1.0 / config_.core.control_rate_hz;
  out.teleop_seq = have_recorded_ ? recorded_.seq : -1;
  out.teleop_utime = have_recorded_ ? recorded_.utime : 0;
  out.teleop_sender = have_recorded_ ? recorded_.sender : "";
  out.state_tick = state_tick;
  // Which joint states it had received: replay feeds exactly those (a state that reached the
  // logger before this command may have reached the controller only after its tick).
  out.sim_state_seq = sim_.seq.last();
  out.hw_state_seq = hw_.seq.last();
  // The IMU sample levelling had; -1 without IMU levelling, which reads none.
  out.imu_seq = config_.levelling.mode == LevelMode::kLevel ? imu_seq_.last() : -1;
  out.torque_enable = true;

  if (!started_) {
    if (have_state_) {
      Start(measured_);
    } else if (tick - first_tick_ >= config_.startup_window_ticks) {
      LegJointArray rest;
      for (auto& q : rest)
        q = JointVector(robot_.rest_rad[0], robot_.rest_rad[1], robot_.rest_rad[2]);
      Start(rest);
    }
  }
  UpdateLockAndDeadman(tick);
  ResumeAfterReset(tick);

  if (!started_) {
    reason_ = "waiting for a joint state";
  } else if (estop_) {
    reason_ = "e-stop by " + estop_by_ +
              ": holding the pose, torque off; MODE_RESET from the lock holder clears it";
    out.torque_enable = false;
  } else {
    StepCore(tick);
  }
  GuardOutput(&out);
  return out;
}

void Controller::UpdateLockAndDeadman(int64_t tick) {
  // Deadman: staleness counted in ticks since the last new seq, so a log replays it.
  if (have_command_ && tick - teleop_tick_ > config_.deadman_ticks) {
    ReleaseLock();
    reason_ = "deadman: no teleop command for " + std::to_string(tick - teleop_tick_) +
              " ticks (limit " + std::to_string(config_.deadman_ticks) +
              "), walking stopped, body frozen";
    deadman_fired_ = true;
  }
  deadman_ = !have_command_;
  if (deadman_) armed_ = false;
}

void Controller::ResumeAfterReset(int64_t tick) {
  if (started_ && estop_ && reset_requested_) {
    estop_ = false;
    armed_ = false;
    const bool fresh = have_state_ && tick - state_seen_tick_ <= config_.deadman_ticks;
    if (fresh && MaxJointDifference(measured_, last_cmd_) > config_.resume_tolerance_rad) {
      core_.Reset(measured_, Mode::kResting);  // the robot moved while limp: start again from it
      last_cmd_ = core_.joints();
    }
  }
  reset_requested_ = false;
}

void Controller::StepCore(int64_t tick) {
  if (!deadman_) {
    if (active_.mode_request == static_cast<int8_t>(ModeRequest::kStand)) core_.RequestStand();
    if (active_.mode_request == static_cast<int8_t>(ModeRequest::kSit)) core_.RequestSit();
    // Fields left at "keep" keep what was asked last, also while a change is pending.
    GaitParams p = core_.requested_gait();
    if (!active_.gait_name.empty()) p.name = active_.gait_name;
    if (active_.stride_m > 0) p.stride_m = active_.stride_m;
    if (active_.foot_height_m > 0) p.foot_height_m = active_.foot_height_m;
    if (active_.k_max > 0) p.k_max = active_.k_max;
    core_.SetGait(p);
  }
  const bool move = !deadman_ && armed_;
  WatchLegs(tick);
  // Touch-down confirmation uses a measured pose only while it is fresh: the state of this
  // tick (lockstep) or of the last two periods (wall clock); the real robot's when it has
  // one, so that a twin simulator beside it does not decide when the robot steps.
  core_.SetMeasured(hw_.FreshAt(tick) ? &hw_.q : sim_.FreshAt(tick) ? &sim_.q : nullptr);
  core_.SetContacts(contacts_.contacts());
  Level(tick);
  core_.Step(move ? MotionOf(active_) : MotionCommand{});
  if (deadman_) {
    if (released_)
      reason_ = "released by the driver: walking stopped, body frozen";
    else if (teleop_tick_ == 0 && !have_recorded_)
      reason_ = "no teleop command yet";
    // else keep the deadman reason set when it tripped
  } else if (!armed_) {
    reason_ = "waiting for a neutral command before moving";
  } else {
    reason_ = core_.activity();
  }
  for (int i = 0; i < kNumLegs; ++i) {
    if (!legs_.failed()[i]) continue;
    const std::string what = "leg " + std::to_string(i + 1) + " failed (" + legs_.reason(i) + ")" +
                             (core_.num_failed() > 1 ? ": standing still" : ": on five legs");
    reason_ = reason_.empty() ? what : reason_ + "; " + what;
  }
}

void Controller::WatchLegs(int64_t tick) {
  // MODE_RESET: the servos are back; the gait asked for returns at the next swing.
  if (legs_reset_requested_) legs_.Clear();
  legs_reset_requested_ = false;
  // Legs are watched while standing, where the commands are the servos' to follow; the
  // measurement is the real robot's when it has one, as for touch-downs.
  SourceState& source = hw_.ObservedAt(tick) ? hw_ : sim_;
  if (core_.mode() == Mode::kStanding && source.ObservedAt(tick) &&
      source.observed_seq != source.monitored_seq) {
    legs_.Observe(last_cmd_, source.position, source.valid);
    source.monitored_seq = source.observed_seq;
  }
  core_.SetFailedLegs(legs_.failed());
}

void Controller::GuardOutput(JointTargets* out) {
  // Last line of defence: finite, within the limits, within the servo's one-tick travel.
  const LegJointArray& q = (started_ && !estop_) ? core_.joints() : last_cmd_;
  for (int i = 0; i < kNumLegs; ++i) {
    const LegKinematics& leg = core_.kinematics().leg(i);
    for (int j = 0; j < 3; ++j) {
      double v = q[i][j];
      if (!std::isfinite(v)) v = last_cmd_[i][j];
      v = std::clamp(v, leg.joint_min()[j], leg.joint_max()[j]);
      if (started_)
        v = std::clamp(v, last_cmd_[i][j] - max_step_rad_, last_cmd_[i][j] + max_step_rad_);
      last_cmd_[i][j] = v;
      out->position[JointIndex(i, j)] = v;
    }
  }
}

ControllerStatus Controller::Status() const {
  ControllerStatus s;
  s.utime = last_utime_;
  s.tick = last_tick_;
  s.controller_id = config_.controller_id;
  s.other_controller_id = other_controller_id_;
  s.other_controller_commands = other_controller_commands_;
  if (estop_) {
    s.mode = ReportedMode::kEstop;
  } else {
    switch (core_.mode()) {
      case Mode::kResting:
        s.mode = ReportedMode::kResting;
        break;
      case Mode::kStandingUp:
        s.mode = ReportedMode::kStandingUp;
        break;
      case Mode::kStanding:
        s.mode = ReportedMode::kStanding;
        break;
      case Mode::kSittingDown:
        s.mode = ReportedMode::kSittingDown;
        break;
    }
  }
  s.gait_name = core_.table().name;
  s.phase = core_.phase();
  s.num_phases = core_.table().num_phases();
  s.k = core_.k();
  s.k_max = core_.gait().k_max;
  s.walking = core_.walking();
  for (int i = 0; i < kNumLegs; ++i) {
    s.lifted[i] = core_.lifted(i);
    const Eigen::Vector3d foot = core_.kinematics().leg(i).FootPosition(last_cmd_[i]);
    for (int a = 0; a < 3; ++a) s.foot_position[3 * i + a] = foot[a];
    s.foot_error_m[i] = (core_.targets()[i] - foot).norm();
    for (int j = 0; j < 3; ++j) s.saturated[JointIndex(i, j)] = (core_.saturated(i) >> j) & 1;
  }
  for (int a = 0; a < 6; ++a) s.body_offset[a] = core_.body_offset()[a];
  s.body_level = {core_.body_level()[0], core_.body_level()[1]};
  s.foot_contact = contacts_.contacts();
  s.foot_load_share = contacts_.shares();
  s.level_held_ticks = leveller_.held_ticks();
  s.stride_m = core_.gait().stride_m;
  s.foot_height_m = core_.gait().foot_height_m;
  s.saturation_count = core_.saturation_count();
  s.awaiting_touchdown = !estop_ && core_.awaiting_touchdown();  // the core does not step in e-stop
  s.touchdown_wait_count = core_.touchdown_wait_count();
  s.touchdown_timeout_count = core_.touchdown_timeout_count();
  s.early_touchdown_count = core_.early_touchdown_count();
  s.blocked_touchdown_count = core_.blocked_touchdown_count();
  s.search_limit_count = core_.search_limit_count();
  s.ground_height_m = core_.ground_height();
  s.stability_margin_m = core_.stability_margin();
  for (int i = 0; i < kNumLegs; ++i) {
    s.leg_failed[i] = legs_.failed()[i];
    s.leg_failure[i] = legs_.reason(i);
  }
  s.deadman = deadman_fired_;
  s.estop = estop_;
  s.active_sender = holder_;
  s.reason = reason_;
  s.rejects.assign(rejects_.begin(), rejects_.end());
  return s;
}

}  // namespace hexapod::gait
