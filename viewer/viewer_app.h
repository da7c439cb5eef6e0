#pragma once

// The viewer's shell: SDL2 window and OpenGL context, the frame loop, LCM wiring, mouse and
// keys, and the --screenshot mode. main.cpp parses the flags into ViewerOptions.

#include <string>

#include "robot_model/description.h"
#include "terrain/terrain.h"
#include "viewer/camera.h"

namespace hexapod::viewer {

struct ViewerOptions {
  std::string lcm_url;             // "" = LCM's default
  std::string robot;               // "" = the default robot (bus/robot_channels.h)
  std::string screenshot;          // non-empty: render once after `after_s`, write PNG, exit
  double after_s = 2.0;            // seconds of listening before the screenshot
  bool require_robot = false;      // screenshot: fail (exit 3) when nothing arrived to draw
  int width = 1280, height = 800;  // window / screenshot size, pixels
  std::string preview;             // non-empty: a kinematic preview pose, no bus
  std::string font;                // TrueType font for the overlay
  int font_px = 15;
  double fps = 30;  // interactive frame-rate cap
  CameraPreset view = CameraPreset::kThreeQuarter;
  double azimuth_deg = NAN, elevation_deg = NAN, distance_m = NAN;  // NaN = the preset's
  bool overlay = true;
  bool help = true;
  bool ghost = true;
  bool contacts = true;
  bool twin_side_by_side = true;
  Terrain terrain;           // --terrain: drawn under the robot (default: the plane z = 0)
  std::string terrain_path;  // its file, "" = none
  int64_t terrain_hash = 0;  // FileHash of the file, compared with the simulator's
};

/// Runs the viewer until the window is closed, q/Escape, SIGINT/SIGTERM, or the screenshot
/// is written. Returns the process exit code (0 ok, 1 runtime failure, 3 --require-robot
/// and nothing to draw). Messages go to stderr.
int RunViewer(const ViewerOptions& options, const RobotDescription& robot);

}  // namespace hexapod::viewer
