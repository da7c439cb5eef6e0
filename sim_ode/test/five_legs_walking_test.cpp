// Tests walking on five legs in the simulator (sim_ode/simulator.cpp FailLeg, driven in
// lockstep in one process by the gait controller core, as hexapod-sim --lockstep --fail-leg
// and hexapod-gait exchange messages): for each leg N = 1..6, walking forward at the paper's
// stride, leg N's servos lose torque; the controller must switch to the five-leg gait within
// one gait cycle, and from then on the robot must stay statically stable by the ground
// truth (feet in contact, centre of mass of every body), walk at half the intact pair gait's
// speed or more, keep its body off the ground and tilt no more than 0.15 rad.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gait_controller/controller_lcm.h"
#include "gait_controller/static_stability.h"
#include "sim_ode/sim_lcm.h"
#include "sim_ode/simulator.h"

namespace hexapod::sim {
namespace {

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(DefaultConfigPath());
  return d;
}

constexpr double kFailAtS = 3.0;  // walking from 0.2 s: three pair-gait cycles before
constexpr double kEndS = 15.0;    // ... and twelve seconds after
constexpr double kSteadyS = 3.0;  // speeds are measured from this long after the failure
constexpr double kMaxTiltRad = 0.15;
constexpr double kOnGroundM = 1e-3;

struct WalkRun {
  int64_t fail_tick = -1, switch_tick = -1;
  double speed_m_s = 0;        // forward, from kFailAtS + kSteadyS to the end (intact: same span)
  double lowest_margin_m = 1;  // ground truth, from the switch on
  double max_tilt_rad = 0;     // from the failure on
  double lowest_body_m = 1;    // the body plate's lowest point above the ground
  std::string gait;            // at the end
  std::string failure;         // the controller's reason for the failed leg
  int64_t cycle_ticks = 0;     // intact: ticks per pair-gait cycle while walking
  int64_t link_contacts = 0;   // physics steps with the body or a link on the ground
};

// The ground truth's margin: the feet on the ground, by walking_test's rule (touching, or
// within 1 mm: a planted foot of the statically indeterminate stance may hover a few tenths
// of a millimetre), the failed leg's left out (limp, it carries nothing), against the centre
// of mass of the body and the eighteen links.
double TrueMargin(const Simulator& sim, int failed_leg) {
  const RobotDescription& r = Robot();
  const Truth& t = sim.observation().truth;
  const double link_mass[3] = {r.coxa.mass_kg, r.femur.mass_kg, r.tibia.mass_kg};
  Eigen::Vector3d moment = r.body_mass_kg * t.body.position;
  double mass = r.body_mass_kg;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int link = 0; link < 3; ++link) {
      moment += link_mass[link] * sim.model().LinkPose(leg, link).position;
      mass += link_mass[link];
    }
  std::vector<Eigen::Vector2d> support;
  for (int leg = 0; leg < kNumLegs; ++leg)
    if (leg != failed_leg &&
        (t.foot_contact[leg] || t.foot_position[leg].z() - r.foot_radius_m < kOnGroundM))
      support.push_back(t.foot_position[leg].head<2>());
  return gait::StaticStabilityMargin(support, (moment / mass).head<2>());
}

// Stands, walks forward at the paper's stride, fails `failed_leg` (-1: none) at kFailAtS.
WalkRun Walk(int failed_leg) {
  Simulator sim(Robot(), LoadSimConfig(DefaultSimConfigPath()));
  gait::ControllerLcm controller(Robot(), gait::ControllerConfig::FromDescription(Robot()));
  const int64_t fail_tick = std::llround(kFailAtS * Robot().gait.control_rate_hz);
  const int64_t steady_tick = std::llround((kFailAtS + kSteadyS) * Robot().gait.control_rate_hz);
  const int64_t end_tick = std::llround(kEndS * Robot().gait.control_rate_hz);
  WalkRun r;
  r.fail_tick = failed_leg >= 0 ? fail_tick : -1;
  double x_steady = 0;
  int64_t walking_ticks = 0, swings = 0;
  for (int64_t n = 0; n < end_tick; ++n) {
    if (failed_leg >= 0 && n == fail_tick) sim.FailLeg(failed_leg);
    joint_state_t state = ToJointState(sim.observation());
    state.seq = n;
    controller.OnJointState(state);
    teleop_cmd_t t{};
    t.sender = "five-legs-test";
    t.seq = n + 1;
    t.walk_m[0] = n >= 10 ? Robot().gait.stride_m : 0;  // neutral first: arms the driver
    controller.OnTeleop(t);
    const joint_cmd_t cmd = controller.Tick(n, SimMicros(sim.time_s()), n);
    const gait_status_t st = controller.Status();
    if (controller.started()) EXPECT_NE(sim.ApplyCommand(FromLcm(cmd)), CommandResult::kRejected);
    sim.StepPeriod();
    const Truth& truth = sim.observation().truth;
    if (n == steady_tick) x_steady = truth.body.position.x();
    if (st.walking) ++walking_ticks;
    if (st.walking && st.k == 0) ++swings;
    if (failed_leg < 0) continue;
    if (r.switch_tick < 0 && st.gait_name == "five-" + std::to_string(failed_leg + 1))
      r.switch_tick = n;
    r.failure = st.leg_failure[failed_leg];
    if (n < fail_tick) continue;
    const Eigen::Vector3d up = truth.body.orientation * Eigen::Vector3d::UnitZ();
    const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0));
    r.max_tilt_rad = std::max(r.max_tilt_rad, tilt);
    r.lowest_body_m =
        std::min(r.lowest_body_m, truth.body.position.z() - Robot().body_thickness_m / 2 * up.z() -
                                      Robot().body_radius_m * std::sin(tilt));
    if (r.switch_tick >= 0)
      r.lowest_margin_m = std::min(r.lowest_margin_m, TrueMargin(sim, failed_leg));
  }
  r.speed_m_s = (sim.observation().truth.body.position.x() - x_steady) /
                ((end_tick - steady_tick) / Robot().gait.control_rate_hz);
  r.gait = controller.Status().gait_name;
  r.link_contacts = sim.statistics().non_foot_contact_steps;
  r.cycle_ticks = swings > 0 ? 3 * walking_ticks / swings : 0;
  return r;
}

const WalkRun& Intact() {
  static const WalkRun r = Walk(-1);
  return r;
}

class FiveLegsWalkingTest : public ::testing::TestWithParam<int> {};

TEST_P(FiveLegsWalkingTest, SwitchesWithinACycleAndWalksStablyOnFiveLegs) {
  const int leg = GetParam() - 1;
  const WalkRun r = Walk(leg);
  std::printf(
      "leg %d: switch after %lld ticks (pair cycle %lld), lowest true margin %.4f m, "
      "speed %.4f m/s (intact %.4f m/s, %.0f %%), max tilt %.3f rad, body %.4f m up, "
      "%lld physics steps with a link on the ground\n",
      leg + 1, static_cast<long long>(r.switch_tick - r.fail_tick),
      static_cast<long long>(Intact().cycle_ticks), r.lowest_margin_m, r.speed_m_s,
      Intact().speed_m_s, 100 * r.speed_m_s / Intact().speed_m_s, r.max_tilt_rad, r.lowest_body_m,
      static_cast<long long>(r.link_contacts));
  ASSERT_GE(r.switch_tick, r.fail_tick) << "never switched to the five-leg gait";
  EXPECT_NE(r.failure.find("cannot track"), std::string::npos) << r.failure;
  EXPECT_EQ(r.gait, "five-" + std::to_string(leg + 1));
  EXPECT_LE(r.switch_tick - r.fail_tick, Intact().cycle_ticks);
  EXPECT_GT(r.lowest_margin_m, 0);
  EXPECT_GE(r.speed_m_s, 0.5 * Intact().speed_m_s);
  EXPECT_GT(r.lowest_body_m, 0);
  EXPECT_LE(r.max_tilt_rad, kMaxTiltRad);
}

TEST(FiveLegsWalkingIntactTest, NoLegFailsWhileTheSixWalk) {
  const WalkRun& r = Intact();
  EXPECT_EQ(r.switch_tick, -1);
  EXPECT_EQ(r.gait, "pair");
  EXPECT_GT(r.speed_m_s, 0.04);  // the README's 0.066 m/s, with room
  EXPECT_GT(r.cycle_ticks, 3 * (Robot().gait.k_max + 1) - 1);
}

INSTANTIATE_TEST_SUITE_P(EachLeg, FiveLegsWalkingTest, ::testing::Range(1, 7),
                         [](const auto& info) { return "leg" + std::to_string(info.param); });

}  // namespace
}  // namespace hexapod::sim
