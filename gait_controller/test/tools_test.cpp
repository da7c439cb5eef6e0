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

namespace {

using nlohmann::json;
const std::string kBin = HEXAPOD_BIN_DIR;

int RunCommand(const std::string& cmd, std::string* out, bool with_stderr = false) {
  FILE* p = popen((cmd + (with_stderr ? " 2>&1" : " 2>/dev/null")).c_str(), "r");
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out->append(buf, n);
  const int s = pclose(p);
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

json Kin(const std::string& args) {
  std::string out;
  EXPECT_EQ(RunCommand(kBin + "/hexapod-kin " + args, &out), 0) << args;
  return json::parse(out);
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
    std::string out;
    EXPECT_NE(RunCommand(kBin + "/hexapod-kin " + bad, &out, true), 0) << bad;
    EXPECT_FALSE(out.empty()) << bad;
  }
}

TEST(HexapodGaitOfflineTest, StandWalkStopAsCsv) {
  const std::string dir = ::testing::TempDir();
  const std::string script = dir + "/offline_test_script.txt", csv = dir + "/offline_test.csv";
  std::ofstream(script) << "0 stand\n4 walk vx=0.04\n6 neutral\n7 end\n";
  std::string out;
  ASSERT_EQ(
      RunCommand(kBin + "/hexapod-gait-offline " + script + " --csv " + csv + " --rate 50", &out),
      0);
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
  out.clear();
  EXPECT_EQ(RunCommand(kBin + "/hexapod-gait-offline " + script + " --csv " + csv, &out, true), 2);
  EXPECT_NE(out.find("banana"), std::string::npos) << out;
  out.clear();
  EXPECT_NE(RunCommand(kBin + "/hexapod-gait-offline " + script + " --csv " + csv + " --rate -5",
                       &out, true),
            0);
}

}  // namespace
