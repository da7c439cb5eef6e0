// Tests gait_controller/kin_main.cpp and gait_offline_main.cpp: runs the real binaries
// (hexapod-kin, hexapod-gait-offline) and checks their JSON and CSV.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/child_process.h"

namespace {

using nlohmann::json;
const std::string kBin = HEXAPOD_BIN_DIR;

// Runs a program of the build with arguments separated by spaces.
hexapod::test::RunResult RunTool(const std::string& tool, const std::string& args) {
  std::vector<std::string> argv = {kBin + "/" + tool};
  std::istringstream words(args);
  for (std::string w; words >> w;) argv.push_back(w);
  return hexapod::test::Run(argv);
}

json Kin(const std::string& args) {
  const hexapod::test::RunResult r = RunTool("hexapod-kin", args);
  EXPECT_EQ(r.status, 0) << args << ": " << r.err;
  return json::parse(r.out);
}

std::string Num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

TEST(HexapodKinTest, ForwardKinematicsAtHome) {
  const json fk = Kin("fk 1 0 0.35 -0.35");
  EXPECT_EQ(fk["leg"], 1);
  EXPECT_NEAR(fk["foot"][0].get<double>(), 0.20045, 1e-4);  // config/tigerbug.toml's home
  EXPECT_NEAR(fk["foot"][2].get<double>(), -0.11428, 1e-4);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(fk["rotation"][r][c].get<double>(), r == c ? 1.0 : 0.0, 1e-12);
  EXPECT_GT(Kin("fk 2 0 0.35 -0.35")["foot"][1].get<double>(), 0.17);  // leg 2 at +60 degrees
}

TEST(HexapodKinTest, AnglesOutsideTheJointLimitsAreNamed) {
  const json home = Kin("fk 1 0 0.35 -0.35");
  EXPECT_EQ(home["within_limits"], true);
  EXPECT_EQ(home["outside_limits"], json::array());
  // The knee's upper limit in config/tigerbug.toml is below 3 rad.
  const json bent = Kin("fk 1 0 3.0 -0.35");
  EXPECT_EQ(bent["within_limits"], false);
  EXPECT_EQ(bent["outside_limits"], json::array({"knee"}));
  EXPECT_EQ(Kin("jacobian 1 -3 0.35 3")["outside_limits"], json::array({"hip", "ankle"}));
}

TEST(HexapodKinTest, JacobianMatchesDifferencesOfFk) {
  const double q[3] = {0.2, 0.4, -0.3}, h = 1e-6;
  const json jac = Kin("jacobian 3 0.2 0.4 -0.3")["jacobian"];
  for (int j = 0; j < 3; ++j) {
    double qp[3] = {q[0], q[1], q[2]}, qm[3] = {q[0], q[1], q[2]};
    qp[j] += h;
    qm[j] -= h;
    const json fp = Kin("fk 3 " + Num(qp[0]) + " " + Num(qp[1]) + " " + Num(qp[2]))["foot"];
    const json fm = Kin("fk 3 " + Num(qm[0]) + " " + Num(qm[1]) + " " + Num(qm[2]))["foot"];
    // JSON keeps 17 digits; central difference error ~1e-12, rounding 1e-16 / h.
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR((fp[r].get<double>() - fm[r].get<double>()) / (2 * h), jac[r][j].get<double>(),
                  1e-7);
  }
}

TEST(HexapodKinTest, InverseRoundTripsAndGeometry) {
  const json foot = Kin("fk 3 0.2 0.4 -0.3")["foot"];
  const json ik = Kin("ik 3 " + Num(foot[0]) + " " + Num(foot[1]) + " " + Num(foot[2]));
  EXPECT_TRUE(ik["reachable"].get<bool>());
  EXPECT_NEAR(ik["joints"][0].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(ik["joints"][1].get<double>(), 0.4, 1e-9);
  EXPECT_NEAR(ik["joints"][2].get<double>(), -0.3, 1e-9);
  EXPECT_FALSE(Kin("ik 1 2.0 0 0")["reachable"].get<bool>());
  const json g = Kin("geometry");
  for (const char* link : {"L1", "L2", "L3", "L4", "L5", "L6"})
    EXPECT_TRUE(g["links_m"].contains(link));
  EXPECT_EQ(g["home_rad"], json::array({0.0, 0.35, -0.35}));
}

TEST(HexapodKinTest, BadInputGivesAnErrorAndNonZeroExit) {
  for (const char* bad :
       {"fk 7 0 0 0", "fk 1 0 nan 0", "fk 1 0", "--config /nonexistent geometry", "wobble"}) {
    const hexapod::test::RunResult r = RunTool("hexapod-kin", bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_FALSE(r.all().empty()) << bad;
  }
}

TEST(HexapodGaitOfflineTest, StandWalkStopAsCsv) {
  const std::string dir = ::testing::TempDir();
  const std::string script = dir + "/offline_test_script.txt", csv = dir + "/offline_test.csv";
  std::ofstream(script) << "0 stand\n4 walk vx=0.04\n6 neutral\n7 end\n";
  ASSERT_EQ(RunTool("hexapod-gait-offline", script + " --csv " + csv + " --rate 50").status, 0);
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "tick,leg,phase,lifted,x,y,z,theta1,theta2,theta3");
  std::map<int, std::vector<std::vector<double>>> ticks;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 10u) << line;
    for (double x : v) ASSERT_TRUE(std::isfinite(x));
    ticks[static_cast<int>(v[0])].push_back(v);
  }
  ASSERT_EQ(ticks.size(), 7u * 50 + 1);
  for (const auto& [t, rows] : ticks) ASSERT_EQ(rows.size(), 6u) << t;
  std::set<int> lifted_counts;
  for (int t = 4 * 50 + 2; t < 6 * 50; ++t) {
    int n = 0;
    for (const auto& r : ticks[t]) n += static_cast<int>(r[3]);
    lifted_counts.insert(n);
  }
  EXPECT_EQ(lifted_counts, std::set<int>{2});  // two feet lifted while walking
  const auto& last = ticks.rbegin()->second;
  double zmin = 1, zmax = -1;
  for (const auto& r : last) {
    EXPECT_EQ(r[3], 0.0);  // all feet down at the end
    zmin = std::min(zmin, r[6]);
    zmax = std::max(zmax, r[6]);
  }
  EXPECT_LT(zmax - zmin, 1e-6);
  EXPECT_GT(std::abs(ticks[260][1][4] - ticks[200][1][4]), 0.005);  // leg 2 moved while walking

  std::ofstream(script) << "0 walk vx=banana\n";
  const hexapod::test::RunResult banana = RunTool("hexapod-gait-offline", script + " --csv " + csv);
  EXPECT_EQ(banana.status, 2);
  EXPECT_NE(banana.all().find("banana"), std::string::npos) << banana.all();
  EXPECT_NE(RunTool("hexapod-gait-offline", script + " --csv " + csv + " --rate -5").status, 0);
}

}  // namespace
