#include "sim_ode/terrain_walk.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>
#include <vector>

#include "gait_controller/controller_lcm.h"
#include "robot_model/attitude.h"
#include "robot_model/fnv1a.h"
#include "sim_ode/lockstep_walk.h"
#include "sim_ode/sim_lcm.h"

namespace hexapod::sim {
namespace {

using Contacts = std::array<bool, kNumLegs>;

void Hash(uint64_t* h, double v) {
  char bytes[sizeof v];
  std::memcpy(bytes, &v, sizeof v);
  *h = Fnv1a(*h, std::string_view(bytes, sizeof v));
}

// Touch-downs and lift-offs of the truth matched by the estimate within one tick, and
// estimated events with no true one within two, from tick `from` on.
ContactAgreement Score(const std::vector<Contacts>& truth, const std::vector<Contacts>& estimate,
                       size_t from) {
  ContactAgreement a;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    auto event = [&](const std::vector<Contacts>& s, int64_t n, bool down) {
      return n > 0 && n < static_cast<int64_t>(s.size()) && s[n][leg] == down &&
             s[n - 1][leg] != down;
    };
    auto near = [&](const std::vector<Contacts>& s, int64_t n, bool down, int reach) {
      for (int d = -reach; d <= reach; ++d)
        if (event(s, n + d, down)) return true;
      return false;
    };
    for (size_t n = from; n < truth.size(); ++n) {
      const auto k = static_cast<int64_t>(n);
      for (bool down : {true, false}) {
        if (event(truth, k, down)) {
          (down ? a.touchdowns : a.liftoffs) += 1;
          if (near(estimate, k, down, 1)) (down ? a.within_one : a.lift_within_one) += 1;
        }
        if (event(estimate, k, down) && !near(truth, k, down, 2)) ++a.false_events;
      }
    }
  }
  return a;
}

}  // namespace

TerrainWalk WalkTerrain(const RobotDescription& robot, const Terrain& terrain,
                        const TerrainWalkOptions& o) {
  Simulator sim(robot, LoadSimConfig(DefaultSimConfigPath()), StartPose::kHome, terrain);
  gait::ControllerConfig config = gait::ControllerConfig::FromDescription(robot);
  config.core.footing = o.footing;
  config.levelling.mode = o.level;
  gait::ControllerLcm controller(robot, config);
  const double rate = robot.gait.control_rate_hz;
  const int64_t walk_from = std::llround(o.walk_from_s * rate);
  const int64_t end = std::llround(o.seconds * rate);
  const int64_t steady_from = walk_from + 2 * (end - walk_from) / 3;
  const Eigen::Vector2d direction = o.walk.normalized();
  const Eigen::Vector2d start = sim.observation().truth.body.position.head<2>();

  TerrainWalk w;
  w.truth_hash = kFnv1aOffset;
  std::vector<Contacts> truth, estimate;
  bool walking = true;
  for (int64_t n = 0; n < end; ++n) {
    const Truth& before = sim.observation().truth;
    // The state this tick's estimate is made from: the truth is scored against it.
    truth.push_back(before.foot_contact);
    w.travelled_m = (before.body.position.head<2>() - start).dot(direction);
    w.reached_m = std::max(w.reached_m, w.travelled_m);
    if (w.travelled_m >= o.stop_after_m) walking = false;
    teleop_cmd_t t{};
    t.sender = "terrain-walk";
    if (n >= walk_from && walking) {
      t.walk_m[0] = robot.gait.stride_m * direction.x();
      t.walk_m[1] = robot.gait.stride_m * direction.y();
    }
    t.foot_height_m = o.foot_height_m;
    LockstepTick(sim, controller, n, t, &w.rejected);
    const gait_status_t st = controller.Status();
    const Truth& now = sim.observation().truth;
    Contacts e;
    for (int leg = 0; leg < kNumLegs; ++leg) e[leg] = st.foot_contact[leg] != 0;
    estimate.push_back(e);
    for (int leg = 0; leg < kNumLegs; ++leg)
      w.max_slip_m = std::max(w.max_slip_m, now.foot_slip_m[leg]);
    Hash(&w.truth_hash, now.body.position.x());
    Hash(&w.truth_hash, now.body.position.y());
    Hash(&w.truth_hash, now.body.position.z());
    for (int a = 0; a < 4; ++a) Hash(&w.truth_hash, now.body.orientation.coeffs()[a]);
    for (const Eigen::Vector3d& f : now.foot_position)
      for (int a = 0; a < 3; ++a) Hash(&w.truth_hash, f[a]);
    if (n < walk_from) continue;
    if (st.walking && st.k == 0) ++w.swings;
    const double tilt = Tilt(now.body.orientation);
    w.max_tilt_rad = std::max(w.max_tilt_rad, tilt);
    if (!w.fell && (tilt > o.fall_tilt_rad || sim.statistics().body_contact_steps > 0)) {
      w.fell = true;
      w.fall_tick = n;
    }
    if (n >= steady_from) {
      const std::array<double, 3> rpy = RollPitchYaw(now.body.orientation);
      for (int a = 0; a < 2; ++a)
        w.steady_roll_pitch_worst[a] = std::max(w.steady_roll_pitch_worst[a], std::abs(rpy[a]));
    }
  }
  const gait_status_t st = controller.Status();
  w.search_ticks = st.touchdown_wait_count;
  w.early_touchdowns = st.early_touchdown_count;
  w.search_limits = st.search_limit_count;
  w.blocked_touchdowns = st.blocked_touchdown_count;
  w.ground_height_m = st.ground_height_m;
  w.link_contact_steps = sim.statistics().non_foot_contact_steps;
  w.body_contact_steps = sim.statistics().body_contact_steps;
  w.contact = Score(truth, estimate, static_cast<size_t>(std::min<int64_t>(end, 50)));
  return w;
}

}  // namespace hexapod::sim
