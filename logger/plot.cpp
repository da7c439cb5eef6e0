#include "logger/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "bus/channels.h"
#include "logger/message_fields.h"

namespace hexapod::logger {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<Sample> ToSamples(const internal::RawSeries& raw, int64_t t0_us) {
  std::vector<Sample> out;
  out.reserve(raw.t_us.size());
  for (size_t i = 0; i < raw.t_us.size(); ++i) {
    out.push_back({static_cast<double>(raw.t_us[i] - t0_us) * 1e-6, raw.values[i]});
  }
  return out;
}

// Roll, pitch, yaw (rad, Z-Y-X convention) of the unit quaternion [w, x, y, z].
std::array<double, 3> RollPitchYaw(const double q[4]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {roll, pitch, yaw};
}

std::string DataFile(const std::vector<Sample>& samples) {
  std::string text;
  char buf[32];
  for (const Sample& s : samples) {
    std::snprintf(buf, sizeof buf, "%.6f", s.t_s);
    text += buf;
    for (double v : s.values) {
      if (std::isfinite(v)) {
        std::snprintf(buf, sizeof buf, " %.9g", v);
        text += buf;
      } else {
        text += " NaN";
      }
    }
    text += "\n";
  }
  return text;
}

std::string TimeLabel(TimeBase base) {
  return base == TimeBase::kLog ? "log time [s]" : "message time (utime) [s]";
}

const char* kJointNames[3] = {"hip", "knee", "ankle"};

std::string Header(const std::string& name, int width, int height) {
  return "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
         " font 'sans,10'\nset output '" + name + ".png'\nset grid\nset key top right\n";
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
    const int64_t t = time_base_ == TimeBase::kLog ? ev.log_utime : msg.utime;
    if constexpr (std::is_same_v<T, gait_status_t>) {
      if (ev.channel != channels::kGaitStatus) return;
      std::vector<double> z(6), up(6);
      for (int leg = 0; leg < 6; ++leg) {
        z[leg] = msg.foot_position[3 * leg + 2];
        up[leg] = msg.lifted[leg] ? 1 : 0;
      }
      foot_z_.Add(t, z);
      lifted_.Add(t, up);
    } else if constexpr (std::is_same_v<T, joint_cmd_t>) {
      if (ev.channel != channels::kJointCmd) return;
      cmd_.Add(t, std::vector<double>(msg.position, msg.position + 18));
    } else if constexpr (std::is_same_v<T, joint_state_t>) {
      if (ev.channel != channels::kJointState) return;
      std::vector<double> q(18);
      for (int j = 0; j < 18; ++j) q[j] = msg.valid[j] ? msg.position[j] : kNaN;
      state_.Add(t, q);
    } else if constexpr (std::is_same_v<T, sim_truth_t>) {
      if (ev.channel != channels::kSimTruth) return;
      const auto rpy = RollPitchYaw(msg.orientation);
      truth_.Add(t, {msg.position[0], msg.position[1], msg.position[2], rpy[0], rpy[1], rpy[2]});
    } else if constexpr (std::is_same_v<T, imu_t>) {
      if (ev.channel != channels::kImu) return;
      const auto rpy = RollPitchYaw(msg.orientation);
      imu_.Add(t, {kNaN, kNaN, kNaN, rpy[0], rpy[1], rpy[2]});
    }
  });
  if (result != DecodeResult::kOk) ++skipped_;
}

PlotData PlotDataBuilder::Finish() const {
  PlotData data;
  data.skipped = skipped_;
  int64_t t0 = std::numeric_limits<int64_t>::max();
  for (const internal::RawSeries* s : {&foot_z_, &cmd_, &state_, &truth_, &imu_}) {
    if (!s->t_us.empty()) t0 = std::min(t0, *std::min_element(s->t_us.begin(), s->t_us.end()));
  }
  data.foot_z = ToSamples(foot_z_, t0);
  data.lifted = ToSamples(lifted_, t0);
  data.joint_cmd = ToSamples(cmd_, t0);
  data.joint_state = ToSamples(state_, t0);
  if (!truth_.t_us.empty()) {
    data.body_pose = ToSamples(truth_, t0);
    data.pose_source = "sim truth";
  } else if (!imu_.t_us.empty()) {
    data.body_pose = ToSamples(imu_, t0);
    data.pose_source = "IMU";
  }
  return data;
}

std::map<std::string, std::string> MakePlotFiles(const PlotData& data, TimeBase time_base,
                                                 std::vector<std::string>* notes) {
  std::map<std::string, std::string> files;
  const std::string xlabel = "set xlabel '" + TimeLabel(time_base) + "'\n";

  if (data.foot_z.empty()) {
    notes->push_back("foot_height, gait_diagram: no HEXAPOD_GAIT_STATUS in the log");
  } else {
    files["foot_height.dat"] = DataFile(data.foot_z);
    std::string gp = Header("foot_height", 1100, 1300);
    gp +=
        "set multiplot layout 6,1 title 'Foot height per leg: z of FK(commanded angles), centre "
        "frame (HEXAPOD\\_GAIT\\_STATUS foot\\_position)'\n";
    gp +=
        "do for [leg=1:6] {\n"
        "  set ylabel sprintf('leg %d  z [m]', leg)\n"
        "  if (leg == 6) { " +
        xlabel.substr(0, xlabel.size() - 1) +
        " } else { unset xlabel }\n"
        "  plot 'foot_height.dat' using 1:(column(leg+1)) with lines lw 1.5 lc leg notitle\n"
        "}\nunset multiplot\n";
    files["foot_height.gp"] = gp;

    files["gait_diagram.dat"] = DataFile(data.lifted);
    gp = Header("gait_diagram", 1100, 450);
    gp += "set title 'Gait diagram: bars = foot in the air (HEXAPOD\\_GAIT\\_STATUS lifted)'\n";
    gp += xlabel + "set ylabel 'leg'\nset yrange [6.6:0.4]\nset ytics 1\nset grid xtics\n";
    // One rectangle per sample in the air, as wide as the sample spacing.
    std::vector<double> steps;
    for (size_t i = 1; i < data.lifted.size(); ++i) {
      steps.push_back(data.lifted[i].t_s - data.lifted[i - 1].t_s);
    }
    double half = 0.01;
    if (!steps.empty()) {
      std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
      half = 0.55 * steps[steps.size() / 2];  // a little overlap: no seams between samples
    }
    char h[32];
    std::snprintf(h, sizeof h, "%.9g", half);
    gp += "set style fill solid 1.0 noborder\nset autoscale xfix\n";
    gp +=
        "plot for [leg=1:6] 'gait_diagram.dat' using 1:(column(leg+1) > 0.5 ? leg : NaN):"
        "($1-" +
        std::string(h) + "):($1+" + h + "):(leg-0.3):(leg+0.3) with boxxy lc leg notitle\n";
    files["gait_diagram.gp"] = gp;
  }

  if (data.joint_cmd.empty() && data.joint_state.empty()) {
    notes->push_back("joints: no HEXAPOD_JOINT_CMD or HEXAPOD_JOINT_STATE in the log");
  } else {
    std::string plots;
    if (!data.joint_cmd.empty()) {
      files["joint_cmd.dat"] = DataFile(data.joint_cmd);
      plots +=
          "'joint_cmd.dat' using 1:(column(col)) with lines lw 1.5 lc rgb '#1f77b4' "
          "title 'commanded'";
    }
    if (!data.joint_state.empty()) {
      files["joint_state.dat"] = DataFile(data.joint_state);
      plots += std::string(plots.empty() ? "" : ", ") +
               "'joint_state.dat' using 1:(column(col)) with lines lw 1.2 dt 2 lc rgb '#d62728' "
               "title 'measured'";
    }
    if (data.joint_cmd.empty()) notes->push_back("joints: no HEXAPOD_JOINT_CMD, measured only");
    if (data.joint_state.empty())
      notes->push_back("joints: no HEXAPOD_JOINT_STATE, commanded only");
    std::string gp = Header("joints", 1500, 1700);
    gp +=
        "set multiplot layout 6,3 title 'Joint angles: commanded (HEXAPOD\\_JOINT\\_CMD) vs "
        "measured (HEXAPOD\\_JOINT\\_STATE)'\n";
    gp += "set key font ',8'\n";
    gp +=
        "do for [leg=1:6] { do for [j=1:3] {\n"
        "  col = 1 + 3*(leg-1) + j\n"
        "  set title sprintf('leg %d %s', leg, word('" +
        std::string(kJointNames[0]) + " " + kJointNames[1] + " " + kJointNames[2] +
        "', j)) offset 0,-0.8\n"
        "  set ylabel 'angle [rad]'\n"
        "  if (leg == 6) { " +
        xlabel.substr(0, xlabel.size() - 1) +
        " } else { unset xlabel }\n"
        "  plot " +
        plots +
        "\n"
        "} }\nunset multiplot\n";
    files["joints.gp"] = gp;
  }

  if (data.body_pose.empty()) {
    notes->push_back("body_pose: no HEXAPOD_SIM_TRUTH or HEXAPOD_IMU in the log");
  } else {
    files["body_pose.dat"] = DataFile(data.body_pose);
    std::string gp = Header("body_pose", 1100, 800);
    const bool truth = data.pose_source == "sim truth";
    gp += "set multiplot layout " + std::string(truth ? "2" : "1") + ",1 title 'Body pose from " +
          (truth ? "sim truth (HEXAPOD\\_SIM\\_TRUTH), world frame" : "the IMU (HEXAPOD\\_IMU)") +
          "'\n";
    if (truth) {
      gp +=
          "set ylabel 'position [m]'\nunset xlabel\n"
          "plot 'body_pose.dat' using 1:2 with lines lw 1.5 title 'x', '' using 1:3 with lines "
          "lw 1.5 title 'y', '' using 1:4 with lines lw 1.5 title 'z'\n";
    }
    gp += xlabel +
          "set ylabel 'attitude [rad]'\n"
          "plot 'body_pose.dat' using 1:5 with lines lw 1.5 title 'roll', '' using 1:6 with lines "
          "lw 1.5 title 'pitch', '' using 1:7 with lines lw 1.5 title 'yaw'\n"
          "unset multiplot\n";
    files["body_pose.gp"] = gp;
  }
  return files;
}

}  // namespace hexapod::logger
