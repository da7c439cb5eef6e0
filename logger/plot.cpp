// MakePlotFiles: the gnuplot data files and scripts of `hexapod-log plot`.

#include "logger/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "robot_model/joint_names.h"

namespace hexapod::logger {
namespace {

// The smallest y span of a panel: float noise (a hip at 1e-16 rad) then reads as flat.
constexpr double kMinSpanRad = 0.01;
constexpr double kMinSpanM = 0.005;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string DataFile(const std::vector<Sample>& samples) {
  std::string text;
  char buf[32];
  for (const Sample& s : samples) {
    std::snprintf(buf, sizeof buf, "%.6f", s.t_s);
    text += buf;
    for (double v : s.values) {
      text += ' ';
      text += std::isfinite(v) ? Num(v) : "NaN";
    }
    text += "\n";
  }
  return text;
}

// Autoscaled, unless the values in `columns` (indices into Sample::values) of every series
// span less than `min_span`: then `min_span` around their middle. Gnuplot would widen a
// constant to [-1:1] and blow noise up to the full panel.
std::string YRange(const std::vector<const std::vector<Sample>*>& series,
                   const std::vector<int>& columns, double min_span) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const std::vector<Sample>* samples : series) {
    for (const Sample& s : *samples) {
      for (int c : columns) {
        if (c < static_cast<int>(s.values.size()) && std::isfinite(s.values[c])) {
          lo = std::min(lo, s.values[c]);
          hi = std::max(hi, s.values[c]);
        }
      }
    }
  }
  if (lo <= hi && hi - lo >= min_span) return "set yrange [*:*]\n";
  const double middle = lo <= hi ? (lo + hi) / 2 : 0;
  return "set yrange [" + Num(middle - min_span / 2) + ":" + Num(middle + min_span / 2) + "]\n";
}

std::string TimeLabel(TimeBase base) {
  return base == TimeBase::kLog ? "log time (receive) [s]" : "message time (utime) [s]";
}

// Gnuplot text: underscores would be subscripts.
std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '_' ? std::string("\\_") : std::string(1, c);
  return out;
}

std::string Header(const std::string& name, int width, int height) {
  return "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
         " font 'sans,10'\nset output '" + name + ".png'\nset grid\nset key top right\n";
}

std::string FootHeight(const PlotData& data, const std::string& xlabel) {
  const bool truth = data.foot_height_source == kFootHeightFromTruth;
  std::string gp = Header("foot_height", 1100, 1300);
  gp += "set offsets 0, 0, graph 0.05, graph 0.05\n";  // stance (0) clear of the axis
  gp += "set multiplot layout 6,1 title 'Foot height above the ground per leg: " +
        std::string(truth ? "sole of the foot, world z (HEXAPOD\\_SIM\\_TRUTH foot\\_position "
                            "- foot radius)"
                          : "z of FK(commanded angles) above the lowest foot "
                            "(HEXAPOD\\_GAIT\\_STATUS foot\\_position)") +
        "'\n";
  for (int leg = 1; leg <= 6; ++leg) {
    gp += "set ylabel 'leg " + std::to_string(leg) + "  height [m]'\n";
    gp += leg == 6 ? xlabel : "unset xlabel\n";
    gp += YRange({&data.foot_height}, {leg - 1}, kMinSpanM);
    gp += "plot 'foot_height.dat' using 1:" + std::to_string(leg + 1) + " with lines lw 1.5 lc " +
          std::to_string(leg) + " notitle\n";
  }
  return gp + "unset multiplot\n";
}

std::string GaitDiagram(const PlotData& data, const std::string& xlabel) {
  std::string gp = Header("gait_diagram", 1100, 450);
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
  const std::string h = Num(half);
  gp += "set style fill solid 1.0 noborder\nset autoscale xfix\n";
  gp += "plot for [leg=1:6] 'gait_diagram.dat' using 1:(column(leg+1) > 0.5 ? leg : NaN):($1-" + h +
        "):($1+" + h + "):(leg-0.3):(leg+0.3) with boxxy lc leg notitle\n";
  return gp;
}

std::string StateFile(const JointStateSeries& s) {
  std::string name = "joint_state_" + s.source + ".dat";
  std::replace(name.begin(), name.end(), ' ', '_');
  return name;
}

std::string Joints(const PlotData& data, const std::string& xlabel) {
  static const char* kStateStyles[3] = {"lw 1.2 dt 2 lc rgb '#d62728'",
                                        "lw 1.2 dt 4 lc rgb '#2ca02c'",
                                        "lw 1.2 dt 3 lc rgb '#9467bd'"};
  std::vector<const std::vector<Sample>*> all = {&data.joint_cmd};
  for (const JointStateSeries& s : data.joint_state) all.push_back(&s.samples);
  std::string gp = Header("joints", 1500, 1700);
  gp +=
      "set multiplot layout 6,3 title 'Joint angles: commanded (HEXAPOD\\_JOINT\\_CMD) vs "
      "measured (HEXAPOD\\_JOINT\\_STATE, one line per source)'\n";
  gp += "set key font ',8'\nset ylabel 'angle [rad]'\n";  // the key on the first panel only
  for (int leg = 1; leg <= 6; ++leg) {
    for (int j = 0; j < 3; ++j) {
      const int index = 3 * (leg - 1) + j;
      const std::string col = std::to_string(index + 2);
      gp +=
          "set title 'leg " + std::to_string(leg) + " " + kJointKindNames[j] + "' offset 0,-0.8\n";
      gp += leg == 6 ? xlabel : "unset xlabel\n";
      gp += index == 0 ? "set key opaque\n" : "unset key\n";
      gp += YRange(all, {index}, kMinSpanRad);
      std::string plot = "plot ";
      if (!data.joint_cmd.empty()) {
        plot += "'joint_cmd.dat' using 1:" + col +
                " with lines lw 1.5 lc rgb '#1f77b4' title 'commanded', ";
      }
      for (size_t k = 0; k < data.joint_state.size(); ++k) {
        plot += '\'';
        plot += StateFile(data.joint_state[k]);
        plot += "' using 1:" + col + " with lines " + kStateStyles[std::min<size_t>(k, 2)] +
                " title 'measured (" + data.joint_state[k].source + ")', ";
      }
      plot.resize(plot.size() - 2);  // the last ", "
      gp += plot + "\n";
    }
  }
  return gp + "unset multiplot\n";
}

std::string BodyPose(const PlotData& data, const std::string& xlabel) {
  std::string gp = Header("body_pose", 1100, 800);
  const bool truth = data.pose_source == "sim truth";
  gp += "set multiplot layout " + std::string(truth ? "2" : "1") + ",1 title 'Body pose from " +
        (truth ? "sim truth (HEXAPOD\\_SIM\\_TRUTH), world frame" : "the IMU (HEXAPOD\\_IMU)") +
        "'\n";
  if (truth) {
    gp += "set ylabel 'position [m]'\nunset xlabel\nset offsets 0, 0, graph 0.25, 0\n";  // room for
                                                                                         // the key
    gp += YRange({&data.body_pose}, {0, 1, 2}, kMinSpanM);
    gp +=
        "plot 'body_pose.dat' using 1:2 with lines lw 1.5 title 'x', '' using 1:3 with lines "
        "lw 1.5 title 'y', '' using 1:4 with lines lw 1.5 title 'z'\n";
  }
  gp += xlabel + "set ylabel 'attitude [rad]'\nset offsets 0, 0, 0, 0\n";
  gp += YRange({&data.body_pose}, {3, 4, 5}, kMinSpanRad);
  gp +=
      "plot 'body_pose.dat' using 1:5 with lines lw 1.5 title 'roll', '' using 1:6 with lines "
      "lw 1.5 title 'pitch', '' using 1:7 with lines lw 1.5 title 'yaw'\n"
      "unset multiplot\n";
  return gp;
}

}  // namespace

std::map<std::string, std::string> MakePlotFiles(const PlotData& data, TimeBase time_base,
                                                 std::vector<std::string>* notes) {
  std::map<std::string, std::string> files;
  std::string xlabel = "set xlabel '" + TimeLabel(time_base) + "'\n";
  if (!data.time_reference.empty()) {
    xlabel = "set xlabel 'message time (utime) [s], on the clock of " +
             Escape(data.time_reference) + "'\n";
  }

  if (data.foot_height.empty()) {
    notes->push_back("foot_height: no HEXAPOD_SIM_TRUTH or HEXAPOD_GAIT_STATUS in the log");
  } else {
    files["foot_height.dat"] = DataFile(data.foot_height);
    files["foot_height.gp"] = FootHeight(data, xlabel);
  }
  if (data.lifted.empty()) {
    notes->push_back("gait_diagram: no HEXAPOD_GAIT_STATUS in the log");
  } else {
    files["gait_diagram.dat"] = DataFile(data.lifted);
    files["gait_diagram.gp"] = GaitDiagram(data, xlabel);
  }

  if (data.joint_cmd.empty() && data.joint_state.empty()) {
    notes->push_back("joints: no HEXAPOD_JOINT_CMD or HEXAPOD_JOINT_STATE in the log");
  } else {
    if (!data.joint_cmd.empty()) files["joint_cmd.dat"] = DataFile(data.joint_cmd);
    for (const JointStateSeries& s : data.joint_state) files[StateFile(s)] = DataFile(s.samples);
    if (data.joint_cmd.empty()) notes->push_back("joints: no HEXAPOD_JOINT_CMD, measured only");
    if (data.joint_state.empty())
      notes->push_back("joints: no HEXAPOD_JOINT_STATE, commanded only");
    files["joints.gp"] = Joints(data, xlabel);
  }

  if (data.body_pose.empty()) {
    notes->push_back("body_pose: no HEXAPOD_SIM_TRUTH or HEXAPOD_IMU in the log");
  } else {
    files["body_pose.dat"] = DataFile(data.body_pose);
    files["body_pose.gp"] = BodyPose(data, xlabel);
  }
  return files;
}

}  // namespace hexapod::logger
