// hexapod-view: draws the hexapod in 3D from the bus (see README.md). Parses the flags and
// hands over to RunViewer.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <map>

#include "bus/flags.h"
#include "robot_model/description.h"
#include "robot_model/kinematics.h"
#include "viewer/preview.h"
#include "viewer/viewer_app.h"

int main(int argc, char** argv) {
  using hexapod::viewer::CameraPreset;
  hexapod::viewer::ViewerOptions opt;
  std::string config = hexapod::DefaultConfigPath();
  opt.font = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

  CLI::App app{
      "hexapod-view: draws the hexapod in 3D from the LCM bus - body, legs (Table I kinematics),\n"
      "ground grid, foot contacts, the commanded pose as a ghost - with an overlay of the gait,\n"
      "safety state and message rates. Subscribes HEXAPOD_JOINT_STATE (sim and hardware),\n"
      "HEXAPOD_SIM_TRUTH, HEXAPOD_IMU, HEXAPOD_JOINT_CMD, HEXAPOD_GAIT_STATUS and\n"
      "HEXAPOD_SIM_SETTINGS (to check that --terrain is the simulator's).\n"
      "Keys: 1-4 views (3/4 of Fig. 2, top, side, front), space pause, g ghost, t twin layout,\n"
      "c contacts, o overlay, h help, s screenshot, q quit; drag orbit, right-drag pan, wheel "
      "zoom."};
  hexapod::bus::AddLcmUrlFlag(app, &opt.lcm_url);
  hexapod::bus::AddRobotFlag(app, &opt.robot);
  app.add_option("--config", config, "robot description (TOML)")->capture_default_str();
  std::string terrain;
  app.add_option("--terrain", terrain,
                 "terrain file to draw (TOML, as hexapod-sim --terrain; default: flat ground)");
  auto* shot = app.add_option("--screenshot", opt.screenshot,
                              "render off-screen after --after seconds, write this PNG and exit");
  app.add_option("--after", opt.after_s, "seconds to listen before the screenshot")
      ->check(hexapod::bus::FiniteRange(0.0, 3600.0))
      ->capture_default_str()
      ->needs(shot);
  app.add_flag("--require-robot", opt.require_robot,
               "with --screenshot: exit 3 without writing when nothing arrived to draw")
      ->needs(shot);
  app.add_option("--width", opt.width, "window / screenshot width, pixels")
      ->check(hexapod::bus::FiniteRange(16, 8192))
      ->capture_default_str();
  app.add_option("--height", opt.height, "window / screenshot height, pixels")
      ->check(hexapod::bus::FiniteRange(16, 8192))
      ->capture_default_str();
  std::string previews;
  for (const std::string& n : hexapod::viewer::PreviewNames())
    previews += (previews.empty() ? "" : ", ") + n;
  app.add_option(
         "--preview", opt.preview,
         "draw a pose computed from the kinematics instead of listening to the bus: " + previews)
      ->check(CLI::IsMember(hexapod::viewer::PreviewNames()));
  const std::map<std::string, CameraPreset> views{{"three-quarter", CameraPreset::kThreeQuarter},
                                                  {"top", CameraPreset::kTop},
                                                  {"side", CameraPreset::kSide},
                                                  {"front", CameraPreset::kFront}};
  app.add_option("--view", opt.view, "camera preset: three-quarter (Fig. 2), top, side, front")
      ->transform(CLI::CheckedTransformer(views, CLI::ignore_case));
  app.add_option("--azimuth", opt.azimuth_deg,
                 "camera azimuth, degrees from +x (overrides the view)")
      ->check(hexapod::bus::FiniteRange(-360.0, 360.0));
  app.add_option("--elevation", opt.elevation_deg, "camera elevation, degrees (overrides the view)")
      ->check(hexapod::bus::FiniteRange(-10.0, 89.5));
  app.add_option("--distance", opt.distance_m, "camera distance, metres (overrides the view)")
      ->check(hexapod::bus::FiniteRange(0.15, 20.0));
  app.add_option("--font", opt.font, "TrueType font of the overlay")->capture_default_str();
  app.add_option("--font-size", opt.font_px, "overlay font size, pixels")
      ->check(hexapod::bus::FiniteRange(6, 96))
      ->capture_default_str();
  app.add_option("--fps", opt.fps, "frame-rate cap of the window")
      ->check(hexapod::bus::FiniteRange(1.0, 240.0))
      ->capture_default_str();
  bool no_overlay = false, no_help = false, no_ghost = false, no_contacts = false;
  std::string twin = "side";
  app.add_flag("--no-overlay", no_overlay, "start without the text overlay (key o)");
  app.add_flag("--no-help", no_help, "start without the key summary (key h)");
  app.add_flag("--no-ghost", no_ghost, "start without the command ghost (key g)");
  app.add_flag("--no-contacts", no_contacts, "start without foot-contact markers (key c)");
  app.add_option("--twin", twin, "sim and hardware together: side (side by side) or overlay")
      ->check(CLI::IsMember({"side", "overlay"}))
      ->capture_default_str();
  if (auto exit_code = hexapod::bus::ParseFlags(app, argc, argv)) return *exit_code;
  opt.overlay = !no_overlay;
  opt.help = !no_help;
  opt.ghost = !no_ghost;
  opt.contacts = !no_contacts;
  opt.twin_side_by_side = twin == "side";

  hexapod::RobotDescription robot;
  try {
    robot = hexapod::LoadRobotDescription(config);
    if (!terrain.empty()) {
      opt.terrain = hexapod::LoadTerrain(terrain);
      opt.terrain_path = terrain;
      opt.terrain_hash = hexapod::FileHash(terrain);
    }
  } catch (const hexapod::ConfigError& e) {
    std::cerr << "hexapod-view: " << e.what() << "\n";
    return 2;
  }
  return hexapod::viewer::RunViewer(opt, robot);
}
