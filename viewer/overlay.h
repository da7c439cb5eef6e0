#pragma once

// The text overlay: gait phase, lifted legs, speed, body height and attitude, deadman and
// e-stop, a twin's divergence, message rates. Pure: lines of text and their colours from a
// ViewerState.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "viewer/scene.h"
#include "viewer/viewer_state.h"

namespace hexapod::viewer {

struct OverlayLine {
  std::string text;
  Rgba colour{0.92f, 0.94f, 0.96f, 1.0f};
};

/// What the viewer itself adds to the overlay.
struct OverlayContext {
  bool paused = false;
  std::string note;          // e.g. "preview: standing pose from the kinematics (no bus)"
  std::string camera_name;   // current preset or "free"
  bool show_rates = true;    // message rates (off for kinematic previews: there is no bus)
  std::string terrain_path;  // the --terrain file drawn, "" = flat ground
  int64_t terrain_hash = 0;  // its FileHash, 0 = flat ground
};

/// A twin agrees (its line drawn green, else amber) below both: rms and largest joint
/// difference over the window, radians.
inline constexpr double kTwinRmsGoalRad = 0.005;
inline constexpr double kTwinMaxGoalRad = 0.03;

/// Roll, pitch, yaw (rad) of a unit quaternion [w, x, y, z] body->world, ZYX convention:
/// R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d RollPitchYaw(const double (&q)[4]);

/// The gait controller's mode constant as a word ("STANDING", ...; "mode N" if unknown).
std::string ModeName(int mode);

/// Leg numbers 1..6 of the true entries, space separated, or "none".
std::string LiftedLegs(const int8_t (&lifted)[6]);

/// The terrain line: what the simulator runs on (HEXAPOD_SIM_SETTINGS) against what is
/// drawn; a warning when they differ (by the files' hashes). Empty without settings.
std::optional<OverlayLine> TerrainLine(const ViewerState& state, const OverlayContext& ctx);

/// The overlay at receive time `now_us`, top line first.
std::vector<OverlayLine> BuildOverlay(const ViewerState& state, int64_t now_us,
                                      const OverlayContext& ctx);

}  // namespace hexapod::viewer
