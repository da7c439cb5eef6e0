#include "gait_controller/controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hexapod::gait {
namespace {

// A sequence number this far behind the last one is a restarted sender, not a reordered or
// duplicated message (UDP on one host never reorders that much).
constexpr int64_t kRestartSeqGap = 1000;

bool AllFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

double MaxAbs(const double* v, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

double MaxJointDifference(const JointArray& a, const JointArray& b) {
  double m = 0;
  for (int i = 0; i < kNumLegs; ++i) m = std::max(m, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return m;
}

}  // namespace

ControllerConfig ControllerConfig::FromDescription(const RobotDescription& robot) {
  ControllerConfig c;
  c.core = GaitCoreConfig::FromDescription(robot);
  c.SetTimeouts(0.5, 0.5);
  return c;
}

gait_config_t ConfigMessage(const ControllerConfig& c) {
  gait_config_t m{};
  m.control_rate_hz = c.core.control_rate_hz;
  m.ik_mode = c.core.ik_mode == IkMode::kOpenLoop ? gait_config_t::IK_OPEN_LOOP
                                                   : gait_config_t::IK_CLOSED_LOOP;
  m.deadman_ticks = c.deadman_ticks;
  m.startup_window_ticks = c.startup_window_ticks;
  m.auto_stand = c.auto_stand;
  m.touchdown_timeout_ticks = c.core.touchdown_timeout_ticks;
  m.touchdown_tolerance_m = c.core.touchdown_tolerance_m;
  m.recentre = c.core.recentre;
  m.recentre_step_fraction = c.core.recentre_step_fraction;
  return m;
}

bool ApplyConfigMessage(const gait_config_t& m, ControllerConfig* config, std::string* why) {
  ControllerConfig c = *config;
  if (!(std::isfinite(m.control_rate_hz) && m.control_rate_hz > 0)) {
    if (why) *why = "control_rate_hz " + std::to_string(m.control_rate_hz);
    return false;
  }
  if (m.ik_mode != gait_config_t::IK_CLOSED_LOOP && m.ik_mode != gait_config_t::IK_OPEN_LOOP) {
    if (why) *why = "ik_mode " + std::to_string(m.ik_mode);
    return false;
  }
  if (m.control_rate_hz != c.core.control_rate_hz) {
    // The rate-derived settings (servo step, stand-up ticks) come from the description at
    // the config's rate: build the config at the recorded rate first.
    if (why)
      *why = "recorded at " + std::to_string(m.control_rate_hz) + " Hz, config built for " +
             std::to_string(c.core.control_rate_hz) + " Hz";
    return false;
  }
  c.core.ik_mode = m.ik_mode == gait_config_t::IK_OPEN_LOOP ? IkMode::kOpenLoop : IkMode::kClosedLoop;
  c.deadman_ticks = m.deadman_ticks;
  c.startup_window_ticks = m.startup_window_ticks;
  c.auto_stand = m.auto_stand;
  c.core.touchdown_timeout_ticks = m.touchdown_timeout_ticks;
  c.core.touchdown_tolerance_m = m.touchdown_tolerance_m;
  c.core.recentre = m.recentre;
  c.core.recentre_step_fraction = m.recentre_step_fraction;
  try {
    c.Validate();
  } catch (const std::invalid_argument& e) {
    if (why) *why = e.what();
    return false;
  }
  *config = c;
  return true;
}

namespace {
int TicksOf(double seconds, double rate_hz) {
  return static_cast<int>(std::lround(seconds * rate_hz));
}
}  // namespace

void ControllerConfig::SetDeadman(double seconds) {
  deadman_ticks = std::max(1, TicksOf(seconds, core.control_rate_hz));
}

void ControllerConfig::SetStartupWindow(double seconds) {
  startup_window_ticks = std::max(0, TicksOf(seconds, core.control_rate_hz));
}

void ControllerConfig::SetTouchdownTimeout(double seconds) {
  core.touchdown_timeout_ticks = std::max(0, TicksOf(seconds, core.control_rate_hz));
}

void ControllerConfig::SetTimeouts(double deadman_s, double startup_window_s) {
  SetDeadman(deadman_s);
  SetStartupWindow(startup_window_s);
}

void ControllerConfig::Validate() const {
  core.Validate();
  if (deadman_ticks < 1) throw std::invalid_argument("deadman timeout must be at least one tick");
  if (startup_window_ticks < 0) throw std::invalid_argument("start-up window must be >= 0 ticks");
  for (double v : {standing_tolerance_rad, resume_tolerance_rad, sane_walk_m, sane_speed_m_s,
                   sane_rate_rad_s, sane_length_m})
    if (!(std::isfinite(v) && v >= 0))
      throw std::invalid_argument("controller tolerances and ranges must be >= 0");
}

Controller::Controller(const RobotDescription& robot, const ControllerConfig& config)
    : robot_(robot), config_(config), core_((config.Validate(), robot), config.core) {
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

bool Controller::ValidateTeleop(const teleop_cmd_t& m, std::string* reason) const {
  if (m.sender.empty()) return *reason = "teleop_no_sender", false;
  if (m.seq < 0) return *reason = "teleop_bad_seq", false;
  const double values[] = {m.walk_m[0],
                           m.walk_m[1],
                           m.yaw_rate,
                           m.body_velocity[0],
                           m.body_velocity[1],
                           m.body_velocity[2],
                           m.body_angular_rate[0],
                           m.body_angular_rate[1],
                           m.body_angular_rate[2],
                           m.stride_m,
                           m.foot_height_m};
  if (!AllFinite(values, 11)) return *reason = "teleop_non_finite", false;
  if (std::hypot(m.walk_m[0], m.walk_m[1]) > config_.sane_walk_m ||
      MaxAbs(m.body_velocity, 3) > config_.sane_speed_m_s ||
      std::abs(m.yaw_rate) > config_.sane_rate_rad_s ||
      MaxAbs(m.body_angular_rate, 3) > config_.sane_rate_rad_s ||
      m.stride_m > config_.sane_length_m || m.foot_height_m > config_.sane_length_m ||
      m.k_max > 10000)
    return *reason = "teleop_out_of_range", false;
  if (!m.gait_name.empty() && GaitByName(m.gait_name) == nullptr)
    return *reason = "teleop_unknown_gait", false;
  if (m.mode_request < teleop_cmd_t::MODE_NONE || m.mode_request > teleop_cmd_t::MODE_RESET)
    return *reason = "teleop_bad_mode", false;
  return true;
}

void Controller::ReleaseLock() {
  holder_.clear();
  holder_seq_ = -1;
  have_command_ = false;
  armed_ = false;
}

void Controller::OnTeleop(const teleop_cmd_t& m) {
  std::string reason;
  if (!ValidateTeleop(m, &reason)) {
    ++rejects_[reason];
    return;
  }
  const bool other = !holder_.empty() && m.sender != holder_;
  if (m.mode_request == teleop_cmd_t::MODE_ESTOP) {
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
    holder_seq_ = -1;
    armed_ = false;
    released_ = false;
  }
  if (m.seq <= holder_seq_) {
    if (holder_seq_ - m.seq < kRestartSeqGap) {
      ++rejects_["teleop_old_seq"];
      return;
    }
    armed_ = false;  // a restarted sender: ask for a neutral command again
  }
  holder_seq_ = m.seq;
  active_ = m;
  have_command_ = true;
  recorded_ = m;
  have_recorded_ = true;
  new_teleop_ = true;
  if (MotionOf(m).IsNeutral()) armed_ = true;
  if (m.mode_request == teleop_cmd_t::MODE_RESET && estop_) reset_requested_ = true;
  if (m.mode_request == teleop_cmd_t::MODE_RELEASE) {
    ReleaseLock();
    released_ = true;
  }
}

void Controller::OnJointState(const joint_state_t& m) {
  if (m.source != joint_state_t::SOURCE_SIM && m.source != joint_state_t::SOURCE_HARDWARE) {
    ++rejects_["joint_state_bad_source"];
    return;
  }
  if (!AllFinite(m.position, kNumJoints) || !AllFinite(m.velocity, kNumJoints) ||
      !AllFinite(m.effort, kNumJoints)) {
    ++rejects_["joint_state_non_finite"];
    return;
  }
  if (MaxAbs(m.position, kNumJoints) > 2 * std::numbers::pi) {
    ++rejects_["joint_state_out_of_range"];
    return;
  }
  auto it = state_seq_.find(m.source);
  if (it != state_seq_.end() && m.seq <= it->second && it->second - m.seq < kRestartSeqGap) {
    ++rejects_["joint_state_old_seq"];
    return;
  }
  state_seq_[m.source] = m.seq;
  for (int j = 0; j < kNumJoints; ++j) {
    if (!m.valid[j]) {
      ++rejects_["joint_state_incomplete"];
      return;
    }
  }
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < 3; ++j) measured_[i][j] = m.position[JointIndex(i, j)];
  have_state_ = true;
  state_seen_tick_ = last_tick_ + 1;
  SourceState& source = m.source == joint_state_t::SOURCE_HARDWARE ? hw_ : sim_;
  source.q = measured_;
  source.seen_tick = state_seen_tick_;
}

void Controller::OnImu(const imu_t& m) {
  const double* arrays[] = {m.accel, m.gyro, m.orientation, m.magnetic};
  const int sizes[] = {3, 3, 4, 3};
  for (int a = 0; a < 4; ++a) {
    if (!AllFinite(arrays[a], sizes[a])) {
      ++rejects_["imu_non_finite"];
      return;
    }
  }
  if (!std::isfinite(m.compass_heading)) {
    ++rejects_["imu_non_finite"];
    return;
  }
  const double qn =
      std::sqrt(m.orientation[0] * m.orientation[0] + m.orientation[1] * m.orientation[1] +
                m.orientation[2] * m.orientation[2] + m.orientation[3] * m.orientation[3]);
  if (std::abs(qn - 1.0) > 0.1) {
    ++rejects_["imu_out_of_range"];
    return;
  }
  if (m.seq <= imu_seq_ && imu_seq_ - m.seq < kRestartSeqGap) {
    ++rejects_["imu_old_seq"];
    return;
  }
  imu_seq_ = m.seq;
}

MotionCommand Controller::MotionOf(const teleop_cmd_t& m) const {
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(m.walk_m[0], m.walk_m[1]);
  c.yaw_rate = m.yaw_rate;
  c.body_velocity = Eigen::Vector3d(m.body_velocity[0], m.body_velocity[1], m.body_velocity[2]);
  c.body_rate =
      Eigen::Vector3d(m.body_angular_rate[0], m.body_angular_rate[1], m.body_angular_rate[2]);
  return c;
}

void Controller::Start(const JointArray& q) {
  JointArray home;
  for (int i = 0; i < kNumLegs; ++i)
    home[i] = JointVector(robot_.home_rad[0], robot_.home_rad[1], robot_.home_rad[2]);
  const bool standing = MaxJointDifference(q, home) <= config_.standing_tolerance_rad;
  core_.Reset(q, standing ? Mode::kStanding : Mode::kResting);
  last_cmd_ = core_.joints();
  started_ = true;
  if (config_.auto_stand) core_.RequestStand();
}

joint_cmd_t Controller::Tick(int64_t tick, int64_t utime, int64_t state_tick) {
  if (first_tick_ < 0) first_tick_ = tick;
  last_tick_ = tick;
  last_utime_ = utime;
  if (new_teleop_) {
    teleop_tick_ = tick;
    new_teleop_ = false;
  }

  joint_cmd_t out{};
  out.utime = utime;
  out.tick = tick;
  out.period_s = 1.0 / config_.core.control_rate_hz;
  out.teleop_seq = have_recorded_ ? recorded_.seq : -1;
  out.teleop_utime = have_recorded_ ? recorded_.utime : 0;
  out.teleop_sender = have_recorded_ ? recorded_.sender : "";
  out.state_tick = state_tick;
  // Which joint states it had received: replay feeds exactly those (a state that reached the
  // logger before this command may have reached the controller only after its tick).
  auto last_seq = [this](int8_t source) {
    auto it = state_seq_.find(source);
    return it == state_seq_.end() ? int64_t{-1} : it->second;
  };
  out.sim_state_seq = last_seq(joint_state_t::SOURCE_SIM);
  out.hw_state_seq = last_seq(joint_state_t::SOURCE_HARDWARE);
  out.torque_enable = true;

  if (!started_) {
    if (have_state_) {
      Start(measured_);
    } else if (tick - first_tick_ >= config_.startup_window_ticks) {
      JointArray rest;
      for (auto& q : rest)
        q = JointVector(robot_.rest_rad[0], robot_.rest_rad[1], robot_.rest_rad[2]);
      Start(rest);
    }
  }

  // Deadman: staleness counted in ticks since the last new seq, so a log replays it.
  if (have_command_ && tick - teleop_tick_ > config_.deadman_ticks) {
    ReleaseLock();
    reason_ = "deadman: no teleop command for " + std::to_string(tick - teleop_tick_) +
              " ticks (limit " + std::to_string(config_.deadman_ticks) +
              "), walking stopped, body frozen";
  }
  deadman_ = !have_command_;
  if (deadman_) armed_ = false;

  if (started_ && estop_ && reset_requested_) {
    reset_requested_ = false;
    estop_ = false;
    armed_ = false;
    const bool fresh = have_state_ && tick - state_seen_tick_ <= config_.deadman_ticks;
    if (fresh && MaxJointDifference(measured_, last_cmd_) > config_.resume_tolerance_rad) {
      core_.Reset(measured_, Mode::kResting);  // the robot moved while limp: start again from it
      last_cmd_ = core_.joints();
    }
  }
  reset_requested_ = false;

  if (!started_) {
    reason_ = "waiting for a joint state";
  } else if (estop_) {
    reason_ = "e-stop by " + estop_by_ +
              ": holding the pose, torque off; MODE_RESET from the lock holder clears it";
    out.torque_enable = false;
  } else {
    if (!deadman_) {
      if (active_.mode_request == teleop_cmd_t::MODE_STAND) core_.RequestStand();
      if (active_.mode_request == teleop_cmd_t::MODE_SIT) core_.RequestSit();
      // Fields left at "keep" keep what was asked last, also while a change is pending.
      GaitParams p = core_.requested_gait();
      if (!active_.gait_name.empty()) p.name = active_.gait_name;
      if (active_.stride_m > 0) p.stride_m = active_.stride_m;
      if (active_.foot_height_m > 0) p.foot_height_m = active_.foot_height_m;
      if (active_.k_max > 0) p.k_max = active_.k_max;
      core_.SetGait(p);
    }
    const bool move = !deadman_ && armed_;
    // Touch-down confirmation uses a measured pose only while it is fresh: the state of this
    // tick (lockstep) or of the last two periods (wall clock); the real robot's when it has
    // one, so that a twin simulator beside it does not decide when the robot steps.
    core_.SetMeasured(hw_.FreshAt(tick) ? &hw_.q : sim_.FreshAt(tick) ? &sim_.q : nullptr);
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
  }

  // Last line of defence: finite, within the limits, within the servo's one-tick travel.
  const JointArray& q = (started_ && !estop_) ? core_.joints() : last_cmd_;
  for (int i = 0; i < kNumLegs; ++i) {
    const LegKinematics& leg = core_.kinematics().leg(i);
    for (int j = 0; j < 3; ++j) {
      double v = q[i][j];
      if (!std::isfinite(v)) v = last_cmd_[i][j];
      v = std::clamp(v, leg.joint_min()[j], leg.joint_max()[j]);
      if (started_)
        v = std::clamp(v, last_cmd_[i][j] - max_step_rad_, last_cmd_[i][j] + max_step_rad_);
      last_cmd_[i][j] = v;
      out.position[JointIndex(i, j)] = v;
    }
  }
  return out;
}

gait_status_t Controller::Status() const {
  gait_status_t s{};
  s.utime = last_utime_;
  s.tick = last_tick_;
  if (estop_) {
    s.mode = gait_status_t::MODE_ESTOP;
  } else {
    switch (core_.mode()) {
      case Mode::kResting:
        s.mode = gait_status_t::MODE_RESTING;
        break;
      case Mode::kStandingUp:
        s.mode = gait_status_t::MODE_STANDING_UP;
        break;
      case Mode::kStanding:
        s.mode = gait_status_t::MODE_STANDING;
        break;
      case Mode::kSittingDown:
        s.mode = gait_status_t::MODE_SITTING_DOWN;
        break;
    }
  }
  s.gait_name = core_.gait().name;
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
  s.stride_m = core_.gait().stride_m;
  s.foot_height_m = core_.gait().foot_height_m;
  s.saturation_count = core_.saturation_count();
  s.awaiting_touchdown = !estop_ && core_.awaiting_touchdown();  // the core does not step in e-stop
  s.touchdown_wait_count = core_.touchdown_wait_count();
  s.touchdown_timeout_count = core_.touchdown_timeout_count();
  s.deadman = deadman_;
  s.estop = estop_;
  s.active_sender = holder_;
  s.reason = reason_;
  s.num_rejects = static_cast<int32_t>(rejects_.size());
  for (const auto& [k, v] : rejects_) {
    s.reject_reason.push_back(k);
    s.reject_count.push_back(v);
  }
  return s;
}

}  // namespace hexapod::gait
