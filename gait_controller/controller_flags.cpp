#include "gait_controller/controller_flags.h"

#include "bus/flags.h"

namespace hexapod::gait {

void AddControllerFlags(CLI::App& app, ControllerFlags* f) {
  app.add_option("--rate", f->rate_hz,
                 "control rate in Hz (default: the description's gait.control_rate, 50)")
      ->check(bus::FiniteRange(1.0, 1000.0));
  app.add_option("--ik-mode", f->ik_mode,
                 "closed (default: each tick corrects target - FK) or open (the paper's Eq. 2)")
      ->check(CLI::IsMember({"closed", "open"}))
      ->capture_default_str();
  app.add_flag("--auto-stand,!--no-auto-stand", f->auto_stand,
               "stand up as soon as started, without a teleop stand request");
  app.add_option("--deadman", f->deadman_s,
                 "seconds (converted to ticks) without a new teleop seq before walking stops and "
                 "the lock frees")
      ->check(bus::FiniteRange(0.001, 60.0))
      ->capture_default_str();
  app.add_option("--startup-window", f->startup_window_s,
                 "seconds to wait for a measured joint state before starting from the rest pose")
      ->check(bus::FiniteRange(0.0, 60.0))
      ->capture_default_str();
  app.add_option("--touchdown-timeout", f->touchdown_timeout_s,
                 "seconds a swing may wait at its end for its feet, measured, to reach the "
                 "ground they were sent to (0: never wait, the paper's fixed timing)")
      ->check(bus::FiniteRange(0.0, 10.0))
      ->capture_default_str();
  app.add_option("--touchdown-tolerance", f->touchdown_tolerance_m,
                 "metres a measured foot may still be above its commanded touch-down point")
      ->check(bus::FiniteRange(1e-5, 0.05))
      ->capture_default_str();
  app.add_flag("--recentre,!--no-recentre", f->recentre,
               "re-centre the stance while walking (default); --no-recentre: the paper's "
               "Table II alone (the stance drifts when the walk vector or yaw rate changes)");
  app.add_option("--level", f->level,
                 "body attitude: off (default, the paper's: parallel to the feet on the ground; "
                 "with --footing adaptive, to the plane through where they touched) or level "
                 "(roll and pitch held level from HEXAPOD_IMU); teleop body commands on top")
      ->check(CLI::IsMember({"off", "level"}))
      ->capture_default_str();
  app.add_option("--level-kp", f->level_kp, "levelling's proportional gain")
      ->check(bus::FiniteRange(0.0, 10.0))
      ->capture_default_str();
  app.add_option("--level-ki", f->level_ki, "levelling's integral gain, 1/s")
      ->check(bus::FiniteRange(0.0, 100.0))
      ->capture_default_str();
  app.add_option("--level-imu-timeout", f->level_imu_timeout_s,
                 "seconds after which an IMU sample is stale: levelling holds its correction")
      ->check(bus::FiniteRange(0.001, 10.0))
      ->capture_default_str();
  app.add_option("--footing", f->footing,
                 "where a swing puts its feet down: blind (default, the paper's: at the height "
                 "it lifted from) or adaptive (where the feet's loads say the ground is; the "
                 "body follows the ground's height)")
      ->check(CLI::IsMember({"blind", "adaptive"}))
      ->capture_default_str();
  app.add_option("--search-depth", f->search_depth_m,
                 "adaptive footing: metres a foot still in the air at its nominal landing "
                 "height goes on down")
      ->check(bus::FiniteRange(0.0, 0.2))
      ->capture_default_str();
  app.add_option("--search-speed", f->search_speed_m_s, "adaptive footing: how fast, m/s")
      ->check(bus::FiniteRange(0.01, 2.0))
      ->capture_default_str();
}

RobotDescription WithRate(RobotDescription robot, const ControllerFlags& flags) {
  if (flags.rate_hz > 0) robot.gait.control_rate_hz = flags.rate_hz;
  return robot;
}

void ApplyControllerFlags(const CLI::App& app, const ControllerFlags& f, bool only_given,
                          ControllerConfig* cfg) {
  auto apply = [&](const char* flag) { return !only_given || app.count(flag) > 0; };
  if (apply("--ik-mode"))
    cfg->core.ik_mode = f.ik_mode == "open" ? IkMode::kOpenLoop : IkMode::kClosedLoop;
  if (apply("--auto-stand")) cfg->auto_stand = f.auto_stand;  // either name counts
  if (apply("--deadman")) cfg->SetDeadman(f.deadman_s);
  if (apply("--startup-window")) cfg->SetStartupWindow(f.startup_window_s);
  if (apply("--touchdown-timeout")) cfg->SetTouchdownTimeout(f.touchdown_timeout_s);
  if (apply("--touchdown-tolerance")) cfg->core.touchdown_tolerance_m = f.touchdown_tolerance_m;
  if (apply("--recentre")) cfg->core.recentre = f.recentre;
  if (apply("--level"))
    cfg->levelling.mode = f.level == "level" ? LevelMode::kLevel : LevelMode::kOff;
  if (apply("--level-kp")) cfg->levelling.kp = f.level_kp;
  if (apply("--level-ki")) cfg->levelling.ki_per_s = f.level_ki;
  if (apply("--level-imu-timeout")) cfg->SetLevelImuTimeout(f.level_imu_timeout_s);
  if (apply("--footing"))
    cfg->core.footing = f.footing == "adaptive" ? Footing::kAdaptive : Footing::kBlind;
  if (apply("--search-depth")) cfg->core.search_depth_m = f.search_depth_m;
  if (apply("--search-speed")) cfg->core.search_speed_m_s = f.search_speed_m_s;
}

}  // namespace hexapod::gait
