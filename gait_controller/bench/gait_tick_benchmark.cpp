// Times one full controller tick for six legs (FK, Jacobian, solve, body transform) with this
// library and the same work with orocos KDL (FK, Jacobian, ChainIkSolverVel_pinv). Also the
// whole GaitCore::Step (walking and body manipulation) and Controller::Tick.
//
//   <build>/bin/gait_tick_benchmark [--benchmark_repetitions=5 ...]

#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <memory>
#include <numbers>
#include <utility>

#include "gait_controller/controller_lcm.h"
#include "gait_controller/diff_ik.h"
#include "gait_controller/gait_core.h"

namespace {

using namespace hexapod;
using namespace hexapod::gait;

const RobotDescription& Robot() {
  static const RobotDescription d = LoadRobotDescription(DefaultConfigPath());
  return d;
}

LegJointArray Home() {
  LegJointArray a;
  for (auto& q : a) q = JointVector(Robot().home_rad[0], Robot().home_rad[1], Robot().home_rad[2]);
  return a;
}

// The per-tick work of the body-manipulation case: every target moves by the inverse of a
// small body motion, then each leg does FK + Jacobian, solves for D = target - FK and steps.
struct OwnTick {
  RobotKinematics kin{Robot()};
  DiffIkParams params;
  LegJointArray q = Home();
  FootArray target;
  Eigen::Isometry3d body_inv, body_fwd;
  int n = 0;
  OwnTick() {
    for (int i = 0; i < kNumLegs; ++i) target[i] = kin.leg(i).FootPosition(q[i]);
    BodyOffset o;
    o << 0.0002, -0.0001, 0.0002, 0.002, -0.001, 0.003;  // one tick of body motion
    body_inv = BodyOffsetPose(o).inverse();
    body_fwd = BodyOffsetPose(o);
  }
  void Tick() {
    // Back and forth every 50 ticks, so the stance stays in reach however long it runs.
    if (++n % 50 == 0) std::swap(body_inv, body_fwd);
    for (int i = 0; i < kNumLegs; ++i) {
      target[i] = body_inv * target[i];
      Eigen::Vector3d foot;
      Eigen::Matrix3d j;
      kin.leg(i).FootPositionAndJacobian(q[i], &foot, &j);
      q[i] = DiffIkStep(kin.leg(i), q[i], j, target[i] - foot, params).q;
    }
  }
};

// The same chain in KDL: Table I's rows with translation (the last two rows only turn the
// foot frame back), D-H as KDL::Frame::DH(a, alpha, d, theta) = RotZ TransZ TransX RotX.
KDL::Chain KdlLeg(int leg) {
  const auto& r = Robot();
  const double half_pi = std::numbers::pi / 2;
  KDL::Chain c;
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                            KDL::Frame::DH(r.L(1), 0, 0, leg * std::numbers::pi / 3)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame::DH(0, 0, -r.L(2), 0)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(r.L(3), half_pi, 0, 0)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(r.L(4), 0, 0, 0)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(r.L(5), 0, 0, -half_pi)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame::DH(r.L(6), 0, 0, -half_pi)));
  return c;
}

struct KdlTick {
  std::array<KDL::Chain, kNumLegs> chains;
  std::array<std::unique_ptr<KDL::ChainFkSolverPos_recursive>, kNumLegs> fk;
  std::array<std::unique_ptr<KDL::ChainJntToJacSolver>, kNumLegs> jac;
  std::array<std::unique_ptr<KDL::ChainIkSolverVel_pinv>, kNumLegs> ik;
  std::array<KDL::JntArray, kNumLegs> q;
  std::array<KDL::Vector, kNumLegs> target;
  KDL::Frame body_inv, body_fwd;
  int n = 0;
  KDL::Jacobian j{3};
  KDL::JntArray dq{3};
  KdlTick() {
    for (int i = 0; i < kNumLegs; ++i) {
      chains[i] = KdlLeg(i);
      fk[i] = std::make_unique<KDL::ChainFkSolverPos_recursive>(chains[i]);
      jac[i] = std::make_unique<KDL::ChainJntToJacSolver>(chains[i]);
      ik[i] = std::make_unique<KDL::ChainIkSolverVel_pinv>(chains[i]);
      q[i] = KDL::JntArray(3);
      for (int k = 0; k < 3; ++k) q[i](k) = Robot().home_rad[k];
      KDL::Frame f;
      fk[i]->JntToCart(q[i], f);
      target[i] = f.p;
    }
    body_fwd =
        KDL::Frame(KDL::Rotation::RPY(0.002, -0.001, 0.003), KDL::Vector(0.0002, -0.0001, 0.0002));
    body_inv = body_fwd.Inverse();
  }
  void Tick() {
    if (++n % 50 == 0) std::swap(body_inv, body_fwd);
    for (int i = 0; i < kNumLegs; ++i) {
      target[i] = body_inv * target[i];
      KDL::Frame f;
      fk[i]->JntToCart(q[i], f);
      jac[i]->JntToJac(q[i], j);  // computed as in our tick (pinv recomputes its own)
      benchmark::DoNotOptimize(j.data);
      ik[i]->CartToJnt(q[i], KDL::Twist(target[i] - f.p, KDL::Vector::Zero()), dq);
      for (int k = 0; k < 3; ++k) q[i](k) += dq(k);
    }
  }
};

// Both implementations describe the same chain: check once before timing.
void CheckSameChain() {
  RobotKinematics kin(Robot());
  KdlTick k;
  const JointVector q(0.2, 0.5, -0.3);
  KDL::JntArray kq(3);
  for (int a = 0; a < 3; ++a) kq(a) = q[a];
  for (int i = 0; i < kNumLegs; ++i) {
    KDL::Frame f;
    k.fk[i]->JntToCart(kq, f);
    KDL::Jacobian j(3);
    k.jac[i]->JntToJac(kq, j);
    const Eigen::Vector3d p = kin.leg(i).FootPosition(q);
    const Eigen::Matrix3d jj = kin.leg(i).Jacobian(q);
    double e = (p - Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z())).norm();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(jj(r, c) - j(r, c)));
    if (e > 1e-12) {
      std::fprintf(stderr, "KDL chain of leg %d disagrees with Table I (%.3g)\n", i + 1, e);
      std::abort();
    }
  }
}

void BM_OwnTick(benchmark::State& state) {
  OwnTick t;
  for (auto _ : state) {
    t.Tick();
    benchmark::DoNotOptimize(t.q);
  }
}
BENCHMARK(BM_OwnTick);

void BM_KdlTick(benchmark::State& state) {
  KdlTick t;
  for (auto _ : state) {
    t.Tick();
    benchmark::DoNotOptimize(t.q);
  }
}
BENCHMARK(BM_KdlTick);

// The whole core tick while walking with body manipulation (pair gait, 0.04 m, yaw rate).
void BM_GaitCoreStep(benchmark::State& state) {
  GaitCoreConfig cfg = GaitCoreConfig::FromDescription(Robot());
  GaitCore g(Robot(), cfg);
  g.Reset(Home(), Mode::kStanding);
  MotionCommand c;
  c.walk_m = Eigen::Vector2d(0.03, 0.01);
  c.yaw_rate = 0.2;
  c.body_rate = Eigen::Vector3d(0.01, 0, 0);
  int64_t n = 0;
  for (auto _ : state) {
    if (++n % 1000 == 0) c.body_rate = -c.body_rate;  // stay inside the body limits
    g.Step(c);
    benchmark::DoNotOptimize(g.joints());
  }
}
BENCHMARK(BM_GaitCoreStep);

// Controller::Tick with a new teleop message each tick (validation, lock, guard, joint_cmd_t).
void BM_ControllerTick(benchmark::State& state) {
  ControllerLcm ctl(Robot(), ControllerConfig::FromDescription(Robot()));
  joint_state_t s{};
  s.source = joint_state_t::SOURCE_SIM;
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < 3; ++j)
      s.position[JointIndex(i, j)] = Robot().home_rad[j], s.valid[JointIndex(i, j)] = true;
  ctl.OnJointState(s);
  teleop_cmd_t cmd{};
  cmd.sender = "bench";
  cmd.seq = 1;
  ctl.OnTeleop(cmd);
  int64_t tick = 0;
  ctl.Tick(tick++, 0);
  cmd.walk_m[0] = 0.03;
  cmd.yaw_rate = 0.2;
  for (auto _ : state) {
    ++cmd.seq;
    ctl.OnTeleop(cmd);
    benchmark::DoNotOptimize(ctl.Tick(tick, tick));
    ++tick;
  }
}
BENCHMARK(BM_ControllerTick);

}  // namespace

int main(int argc, char** argv) {
  CheckSameChain();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
