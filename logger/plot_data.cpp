// PlotDataBuilder: the plotted series of a log, on one time axis (plot_time.h).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "bus/channels.h"
#include "bus/enum_names.h"
#include "logger/message_fields.h"
#include "logger/plot.h"
#include "logger/plot_time.h"
#include "robot_model/attitude.h"

namespace hexapod::logger {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Each sample's time on the plot's clock, µs.
std::vector<double> Times(const internal::RawSeries& raw, TimeBase base,
                          const ReferenceClock& clock) {
  std::vector<double> t(raw.log_us.size());
  for (size_t i = 0; i < t.size(); ++i) {
    t[i] = base == TimeBase::kLog ? static_cast<double>(raw.log_us[i])
                                  : clock.Place(raw.log_us[i], raw.utime_us[i]);
  }
  return t;
}

std::vector<Sample> ToSamples(const std::vector<double>& t_us,
                              const std::vector<std::vector<double>>& values, double t0_us) {
  std::vector<Sample> out;
  out.reserve(t_us.size());
  for (size_t i = 0; i < t_us.size(); ++i) out.push_back({(t_us[i] - t0_us) * 1e-6, values[i]});
  return out;
}

// Foot z (centre frame) above the lowest of the six feet at each sample.
std::vector<std::vector<double>> AboveLowestFoot(const std::vector<std::vector<double>>& z) {
  std::vector<std::vector<double>> out = z;
  for (std::vector<double>& feet : out) {
    const double lowest = *std::min_element(feet.begin(), feet.end());
    for (double& f : feet) f -= lowest;
  }
  return out;
}

}  // namespace

void PlotDataBuilder::Add(const Event& ev) {
  const bool plotted = ev.channel == channels::kGaitStatus || ev.channel == channels::kJointCmd ||
                       ev.channel == channels::kJointState || ev.channel == channels::kSimTruth ||
                       ev.channel == channels::kImu;
  if (!plotted) return;
  const std::string type = DetectType(ev.channel, ev.data, ev.size);
  const DecodeResult result = DecodeAs(type, ev.data, ev.size, [&](const auto& msg) {
    using T = std::decay_t<decltype(msg)>;
    const int64_t log = ev.log_utime;
    if constexpr (std::is_same_v<T, gait_status_t>) {
      if (ev.channel != channels::kGaitStatus) return;
      std::vector<double> z(6), up(6);
      for (int leg = 0; leg < 6; ++leg) {
        z[leg] = msg.foot_position[3 * leg + 2];
        up[leg] = msg.lifted[leg] ? 1 : 0;
      }
      status_z_.Add(log, msg.utime, z);
      lifted_.Add(log, msg.utime, up);
    } else if constexpr (std::is_same_v<T, joint_cmd_t>) {
      if (ev.channel != channels::kJointCmd) return;
      cmd_.Add(log, msg.utime, std::vector<double>(msg.position, msg.position + 18));
    } else if constexpr (std::is_same_v<T, joint_state_t>) {
      if (ev.channel != channels::kJointState) return;
      std::vector<double> q(18);
      for (int j = 0; j < 18; ++j) q[j] = msg.valid[j] ? msg.position[j] : kNaN;
      state_[msg.source].Add(log, msg.utime, q);
    } else if constexpr (std::is_same_v<T, sim_truth_t>) {
      if (ev.channel != channels::kSimTruth) return;
      const auto rpy = RollPitchYaw(msg.orientation);
      truth_.Add(log, msg.utime,
                 {msg.position[0], msg.position[1], msg.position[2], rpy[0], rpy[1], rpy[2]});
      std::vector<double> sole_z(6);
      for (int leg = 0; leg < 6; ++leg) {
        sole_z[leg] = msg.foot_position[3 * leg + 2] - foot_radius_m_;
      }
      truth_feet_z_.Add(log, msg.utime, sole_z);
    } else if constexpr (std::is_same_v<T, imu_t>) {
      if (ev.channel != channels::kImu) return;
      const auto rpy = RollPitchYaw(msg.orientation);
      imu_.Add(log, msg.utime, {kNaN, kNaN, kNaN, rpy[0], rpy[1], rpy[2]});
    }
  });
  if (result != DecodeResult::kOk) ++skipped_;
}

PlotData PlotDataBuilder::Finish() const {
  PlotData data;
  data.skipped = skipped_;

  // The reference clock: the first stream of this list that the log has.
  std::vector<std::pair<const internal::RawSeries*, std::string>> streams = {
      {&cmd_, channels::kJointCmd},
      {&status_z_, channels::kGaitStatus},
      {&truth_, channels::kSimTruth}};
  for (const auto& [source, raw] : state_) {
    streams.push_back(
        {&raw, std::string(channels::kJointState) + " (" + bus::JointSourceName(source) + ")"});
  }
  streams.push_back({&imu_, channels::kImu});
  const internal::RawSeries* reference = nullptr;
  for (const auto& [raw, name] : streams) {
    if (raw->empty()) continue;
    reference = raw;
    data.time_reference = name;
    break;
  }
  const ReferenceClock clock = reference && time_base_ == TimeBase::kUtime
                                   ? ReferenceClock(reference->log_us, reference->utime_us)
                                   : ReferenceClock({}, {});
  if (time_base_ == TimeBase::kLog) data.time_reference.clear();

  double t0 = std::numeric_limits<double>::infinity();
  for (const auto& [raw, name] : streams) {
    for (double t : Times(*raw, time_base_, clock)) t0 = std::min(t0, t);
  }
  const auto samples = [&](const internal::RawSeries& raw) {
    return ToSamples(Times(raw, time_base_, clock), raw.values, t0);
  };

  if (!truth_feet_z_.empty()) {
    data.foot_height = samples(truth_feet_z_);
    data.foot_height_source = kFootHeightFromTruth;
  } else if (!status_z_.empty()) {
    data.foot_height =
        ToSamples(Times(status_z_, time_base_, clock), AboveLowestFoot(status_z_.values), t0);
    data.foot_height_source = kFootHeightFromStatus;
  }
  data.lifted = samples(lifted_);
  data.joint_cmd = samples(cmd_);
  // Sim first, then hardware, then any other source by number.
  for (const int source : {int{joint_state_t::SOURCE_SIM}, int{joint_state_t::SOURCE_HARDWARE}}) {
    if (state_.count(source))
      data.joint_state.push_back({bus::JointSourceName(source), samples(state_.at(source))});
  }
  for (const auto& [source, raw] : state_) {
    if (source != joint_state_t::SOURCE_SIM && source != joint_state_t::SOURCE_HARDWARE) {
      data.joint_state.push_back({bus::JointSourceName(source), samples(raw)});
    }
  }
  if (!truth_.empty()) {
    data.body_pose = samples(truth_);
    data.pose_source = "sim truth";
  } else if (!imu_.empty()) {
    data.body_pose = samples(imu_);
    data.pose_source = "IMU";
  }
  return data;
}

}  // namespace hexapod::logger
