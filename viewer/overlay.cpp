#include "viewer/overlay.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bus/enum_names.h"
#include "robot_model/attitude.h"
#include "robot_model/joint_names.h"

namespace hexapod::viewer {
namespace {

constexpr Rgba kTitle{1.0f, 1.0f, 1.0f, 1.0f};
constexpr Rgba kDim{0.65f, 0.68f, 0.72f, 1.0f};
constexpr Rgba kGood{0.45f, 0.90f, 0.45f, 1.0f};
constexpr Rgba kWarn{1.0f, 0.80f, 0.25f, 1.0f};
constexpr Rgba kAlarm{1.0f, 0.30f, 0.25f, 1.0f};
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string Format(const char* fmt, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

}  // namespace

Eigen::Vector3d RollPitchYaw(const double (&q)[4]) {
  const std::array<double, 3> a = hexapod::RollPitchYaw(q);
  return {a[0], a[1], a[2]};
}

std::string ModeName(int mode) {
  std::string name = bus::GaitModeName(mode);
  if (name.rfind("mode ", 0) == 0) return name;
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

std::string LiftedLegs(const int8_t (&lifted)[6]) {
  std::string s;
  for (int leg = 0; leg < 6; ++leg) {
    if (!lifted[leg]) continue;
    if (!s.empty()) s += ' ';
    s += std::to_string(leg + 1);
  }
  return s.empty() ? "none" : s;
}

std::optional<OverlayLine> TerrainLine(const ViewerState& state, const OverlayContext& ctx) {
  const auto& s = state.sim_settings();
  if (!s) return std::nullopt;
  auto name = [](const std::string& path) { return path.empty() ? std::string("flat") : path; };
  if (s->terrain_hash == ctx.terrain_hash)
    return OverlayLine{"terrain " + name(s->terrain_path), kDim};
  return OverlayLine{"TERRAIN: the simulator runs on " + name(s->terrain_path) + ", drawn is " +
                         name(ctx.terrain_path) + " (give --terrain " + name(s->terrain_path) + ")",
                     kWarn};
}

std::vector<OverlayLine> BuildOverlay(const ViewerState& state, int64_t now_us,
                                      const OverlayContext& ctx) {
  std::vector<OverlayLine> out;
  std::string title = "hexapod-view";
  if (!ctx.camera_name.empty()) title += "   view: " + ctx.camera_name;
  if (ctx.paused) title += "   [PAUSED]";
  out.push_back({title, ctx.paused ? kWarn : kTitle});
  if (!ctx.note.empty()) out.push_back({ctx.note, kWarn});
  std::string legend;
  if (state.sim_joints()) legend += "blue: simulator   ";
  if (state.hardware_joints()) legend += "orange: hardware   ";
  if (state.joint_cmd()) legend += "green ghost: command";
  if (!legend.empty()) out.push_back({legend, kDim});

  // Time: the simulator's (its joint states' utime), when one runs.
  if (const auto& sim = state.sim_joints()) {
    out.push_back({Format("sim time %.2f s", static_cast<double>(sim->utime) * 1e-6), kDim});
  }

  if (auto terrain = TerrainLine(state, ctx)) out.push_back(*terrain);

  // Gait.
  if (const auto& g = state.gait_status()) {
    const bool fresh = state.Fresh(Channel::kGaitStatus, now_us);
    // The step k of the swing only while one runs (k is -1 or past k_max between swings).
    const bool in_swing = g->walking && g->k >= 0 && g->k <= g->k_max;
    const std::string k = in_swing ? Format("  k %d/%d", g->k, g->k_max) : "";
    std::string line =
        Format("%s  gait %s  phase %d/%d%s%s", ModeName(g->mode).c_str(), g->gait_name.c_str(),
               g->phase, g->num_phases, k.c_str(), g->walking ? "  walking" : "");
    out.push_back({line, fresh ? kTitle : kDim});
    out.push_back({"lifted legs: " + LiftedLegs(g->lifted), fresh ? kTitle : kDim});
    out.push_back(
        {Format("stride %.3f m  foot height %.4f m", g->stride_m, g->foot_height_m), kDim});
    out.push_back(
        {Format("body offset %+.3f %+.3f %+.3f m  %+.1f %+.1f %+.1f deg", g->body_offset[0],
                g->body_offset[1], g->body_offset[2], g->body_offset[3] * kRadToDeg,
                g->body_offset[4] * kRadToDeg, g->body_offset[5] * kRadToDeg),
         kDim});
    if (g->estop) {
      out.push_back({"E-STOP latched", kAlarm});
    } else if (g->deadman) {
      out.push_back({"DEADMAN: teleop stale, walking stopped", kAlarm});
    } else {
      out.push_back(
          {"deadman ok   e-stop off" +
               (g->active_sender.empty() ? std::string() : "   lock: " + g->active_sender),
           kGood});
    }
    if (!g->reason.empty()) out.push_back({"reason: " + g->reason, kWarn});
    if (g->saturation_count > 0) {
      out.push_back({Format("joint saturation: %lld joint-ticks",
                            static_cast<long long>(g->saturation_count)),
                     kWarn});
    }
  } else {
    out.push_back({"gait: no HEXAPOD_GAIT_STATUS", kDim});
    out.push_back({"deadman / e-stop: unknown (no controller)", kDim});
  }

  // Twin: the simulator's divergence from the hardware (hexapod-twin-compare).
  if (const auto& d = state.twin_divergence()) {
    const bool fresh = state.Fresh(Channel::kTwinDivergence, now_us);
    const bool agree = d->rms_rad < kTwinRmsGoalRad && d->max_abs_rad < kTwinMaxGoalRad;
    const std::string worst = d->worst_joint >= 0 ? " (" + JointName(d->worst_joint) + ")" : "";
    out.push_back({Format("twin, last %.0f s: rms %.4f rad  max %.3f rad%s  lag %+.1f ms",
                          d->window_s, d->rms_rad, d->max_abs_rad, worst.c_str(), d->lag_s * 1e3),
                   !fresh  ? kDim
                   : agree ? kGood
                           : kWarn});
    out.push_back(
        {Format("twin, whole run: rms %.4f rad  max %.3f rad", d->run_rms_rad, d->run_max_abs_rad),
         kDim});
  }

  // Body: truth first, else what the IMU says.
  if (const auto& t = state.sim_truth()) {
    const Eigen::Vector3d rpy = RollPitchYaw(t->orientation) * kRadToDeg;
    const double speed = std::hypot(t->linear_velocity[0], t->linear_velocity[1]);
    int contacts = 0;
    for (int8_t c : t->foot_contact) contacts += c ? 1 : 0;
    out.push_back(
        {Format("speed %.3f m/s  height %.3f m  feet down %d/6", speed, t->position[2], contacts),
         kTitle});
    out.push_back({Format("attitude roll %+.1f  pitch %+.1f  yaw %+.1f deg (sim truth)", rpy[0],
                          rpy[1], rpy[2]),
                   kTitle});
  } else if (const auto& imu = state.imu()) {
    const Eigen::Vector3d rpy = RollPitchYaw(imu->orientation) * kRadToDeg;
    out.push_back({"speed, height: n/a (no HEXAPOD_SIM_TRUTH)", kDim});
    out.push_back(
        {Format("attitude roll %+.1f  pitch %+.1f  yaw %+.1f deg (IMU)", rpy[0], rpy[1], rpy[2]),
         kTitle});
  } else {
    out.push_back({"speed, height, attitude: n/a (no SIM_TRUTH or IMU)", kDim});
  }

  // Rates.
  for (int i = 0; ctx.show_rates && i < kNumChannels; ++i) {
    const Channel c = static_cast<Channel>(i);
    const ChannelStats& s = state.stats(c);
    if (c == Channel::kTwinDivergence && s.received == 0 && s.rejected == 0) continue;  // no twin
    std::string line = Format("%-16s", ChannelLabel(c));
    Rgba colour = kDim;
    if (s.received == 0) {
      line += "   --";
    } else {
      line += Format(" %6.1f Hz", s.rate.RateHz(now_us));
      if (!state.Fresh(c, now_us)) {
        line += Format("  stale %.1f s", s.AgeS(now_us));
        colour = kWarn;
      } else {
        colour = kTitle;
      }
    }
    if (s.rejected > 0) {
      line += Format("  rejected %lld", static_cast<long long>(s.rejected));
      colour = kWarn;
    }
    out.push_back({line, colour});
  }
  return out;
}

}  // namespace hexapod::viewer
