// The figures of one mission, recorded tick by tick (sweep/metrics.h).
#include "sweep/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "robot_model/attitude.h"
#include "sim_ode/true_stability.h"

namespace hexapod::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kGravity = 9.81;  // m/s^2, as in the simulator

}  // namespace

std::vector<std::pair<std::string, double>> NamedMetrics(const MissionMetrics& m) {
  auto d = [](int64_t v) { return static_cast<double>(v); };
  return {{"distance_m", m.distance_m},
          {"path_length_m", m.path_length_m},
          {"walking_time_s", m.walking_time_s},
          {"speed_m_s", m.speed_m_s},
          {"heading_change_rad", m.heading_change_rad},
          {"heading_error_rad", m.heading_error_rad},
          {"roll_rms_rad", m.roll_rms_rad},
          {"pitch_rms_rad", m.pitch_rms_rad},
          {"max_tilt_rad", m.max_tilt_rad},
          {"height_swing_m", m.height_swing_m},
          {"min_stability_margin_m", m.min_stability_margin_m},
          {"foot_slip_m", m.foot_slip_m},
          {"energy_j", m.energy_j},
          {"cost_of_transport", m.cost_of_transport},
          {"swings", d(m.swings)},
          {"touchdown_wait_ticks", d(m.touchdown_wait_ticks)},
          {"touchdown_timeouts", d(m.touchdown_timeouts)},
          {"not_lifted_pair_ticks", d(m.not_lifted_pair_ticks)},
          {"standing_foot_up_ticks", d(m.standing_foot_up_ticks)},
          {"link_contact_steps", d(m.link_contact_steps)},
          {"rejected_commands", d(m.rejected_commands)},
          {"duration_s", m.duration_s}};
}

std::vector<std::string> MetricNames() {
  std::vector<std::string> names;
  for (const auto& [name, value] : NamedMetrics(MissionMetrics{})) names.push_back(name);
  return names;
}

MetricsRecorder::MetricsRecorder(const RobotDescription& robot, const sim::Simulator& sim)
    : robot_(robot), slip_(robot.foot_radius_m) {
  const sim::Truth& t = sim.observation().truth;
  start_position_ = last_position_ = t.body.position;
  start_yaw_ = last_yaw_ = RollPitchYaw(t.body.orientation)[2];
  min_height_m_ = std::numeric_limits<double>::infinity();
  max_height_m_ = -std::numeric_limits<double>::infinity();
  m_.min_stability_margin_m = std::numeric_limits<double>::infinity();
}

void MetricsRecorder::OnTick(const sim::Simulator& sim, const teleop_cmd_t& teleop,
                             const gait_status_t& st) {
  const sim::Truth& t = sim.observation().truth;
  const double dt = sim.period_s();
  const double yaw = RollPitchYaw(t.body.orientation)[2];
  yaw_turned_ += std::remainder(yaw - last_yaw_, 2 * std::numbers::pi);
  last_yaw_ = yaw;
  const double step_m = (t.body.position - last_position_).head<2>().norm();
  last_position_ = t.body.position;

  const sim::OdeModel& model = sim.model();
  for (int leg = 0; leg < kNumLegs; ++leg)
    slip_.Sample(leg, t.foot_contact[leg], t.foot_position[leg],
                 model.LinkPose(leg, 2).orientation);
  for (int j = 0; j < kNumJoints; ++j)
    m_.energy_j += std::abs(model.JointTorque(j) * model.JointRate(j)) * dt;
  last_status_ = st;
  if (!st.walking) {
    last_k_ = -1;
    // Standing (still or moving the body) with no foot lifted: all six must be on the ground.
    bool any_lifted = false;
    for (int leg = 0; leg < kNumLegs; ++leg) any_lifted |= st.lifted[leg];
    if (st.mode == gait_status_t::MODE_STANDING && !any_lifted) {
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (!sim::FootOnGround(robot_, t, leg)) {
          ++m_.standing_foot_up_ticks;
          break;
        }
      }
    }
    return;
  }

  ++walking_ticks_;
  walking_path_m_ += step_m;
  if (st.k == st.k_max && last_k_ != st.k_max) ++m_.swings;
  last_k_ = st.k;
  const std::array<double, 3> rpy = RollPitchYaw(t.body.orientation);
  roll_sq_ += rpy[0] * rpy[0];
  pitch_sq_ += rpy[1] * rpy[1];
  min_height_m_ = std::min(min_height_m_, t.body.position.z());
  max_height_m_ = std::max(max_height_m_, t.body.position.z());

  // The gait turns the lifted feet by the yaw rate over each sub-step (not while waiting for
  // a touch-down); the body follows by lifted / standing of that (1/2 for the pair gait).
  int lifted = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) lifted += st.lifted[leg] ? 1 : 0;
  if (!st.awaiting_touchdown && lifted < kNumLegs)
    commanded_turn_rad_ += teleop.yaw_rate * dt * lifted / (kNumLegs - lifted);

  bool exact = true;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool in_air = !sim::FootOnGround(robot_, t, leg);
    if (st.lifted[leg] ? (!in_air && !st.awaiting_touchdown) : in_air) exact = false;
  }
  if (!exact) ++m_.not_lifted_pair_ticks;
  m_.min_stability_margin_m = std::min(m_.min_stability_margin_m, sim::TrueStabilityMargin(sim));
}

MissionMetrics MetricsRecorder::Finish(const sim::Simulator& sim) const {
  MissionMetrics m = m_;
  const sim::Statistics& stats = sim.statistics();
  const Eigen::Vector3d end = sim.observation().truth.body.position;
  m.duration_s = sim.time_s();
  m.distance_m = (end - start_position_).head<2>().norm();
  m.path_length_m = stats.distance_m;
  m.walking_time_s = static_cast<double>(walking_ticks_) * sim.period_s();
  m.heading_change_rad = yaw_turned_;
  m.heading_error_rad = std::abs(yaw_turned_ - commanded_turn_rad_);
  m.max_tilt_rad = stats.max_tilt_rad;
  m.foot_slip_m = slip_.max_stance_slide_m();
  m.touchdown_wait_ticks = last_status_.touchdown_wait_count;
  m.touchdown_timeouts = last_status_.touchdown_timeout_count;
  m.link_contact_steps = stats.non_foot_contact_steps;
  if (walking_ticks_ > 0) {
    const double n = static_cast<double>(walking_ticks_);
    m.speed_m_s = walking_path_m_ / m.walking_time_s;
    m.roll_rms_rad = std::sqrt(roll_sq_ / n);
    m.pitch_rms_rad = std::sqrt(pitch_sq_ / n);
    m.height_swing_m = max_height_m_ - min_height_m_;
  } else {
    m.speed_m_s = m.roll_rms_rad = m.pitch_rms_rad = m.height_swing_m = kNaN;
    m.min_stability_margin_m = kNaN;
  }
  const double weight_n = robot_.TotalMassKg() * kGravity;
  m.cost_of_transport = m.distance_m > 1e-3 ? m.energy_j / (weight_n * m.distance_m) : kNaN;
  return m;
}

}  // namespace hexapod::sweep
