// Tests viewer/main.cpp (hexapod-view, the real binary): its command line, and its
// screenshots under Xvfb against joint states and ground truth published on the bus (this
// test runs in a private network namespace, see cmake/HexapodTesting.cmake). The picture
// must not be blank, must show the robot, and must change when the published pose changes.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "robot_model/description.h"
#include "tests/support/child_process.h"
#include "viewer/image.h"
#include "viewer/preview.h"

namespace hexapod::viewer {
namespace {

namespace fs = std::filesystem;
const std::string kView = std::string(HEXAPOD_BIN_DIR) + "/hexapod-view";
const std::string kUrl = "udpm://239.255.76.67:7667?ttl=0";

std::string Slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

fs::path TempDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("hexapod_view_test_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// In the sanitizer build LeakSanitizer reports, at the viewer's exit, allocations inside SDL's
// D-Bus connection and Mesa's llvmpipe driver that those libraries never free; they are not
// the viewer's (its own code is leak-checked by the unit tests), so the GL runs skip them.
const char* const kNoThirdPartyLeaks = "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0";

// Runs argv with extra environment entries ("NAME=value"): its exit status and output.
hexapod::test::RunResult RunProcess(const std::vector<std::string>& argv,
                                    const std::vector<std::string>& env = {},
                                    double timeout_s = 60) {
  return hexapod::test::Run(argv, timeout_s, env);
}

// A private X server for the screenshots; Xvfb picks a free display and tells us which.
class Xvfb {
 public:
  Xvfb() {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      close(fds[0]);
      const std::string fd = std::to_string(fds[1]);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1024x768x24", "-nolisten",
             "tcp", "-noreset", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    std::string number;
    pollfd p{fds[0], POLLIN, 0};
    char c;
    while (poll(&p, 1, 15000) > 0 && read(fds[0], &c, 1) == 1 && c != '\n') number += c;
    close(fds[0]);
    if (!number.empty()) display_ = ":" + number;
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

// Publishes a pose as the simulator would (joint state + ground truth), 50 Hz, until stopped.
// With `hardware`, also the same joints as a hardware joint state.
class PosePublisher {
 public:
  PosePublisher(const PreviewPose& pose, bool hardware) {
    thread_ = std::thread([this, pose, hardware] {
      std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(kUrl));
      int64_t seq = 0;
      while (!stop_) {
        const int64_t now = bus::WallTimeMicros();
        joint_state_t js = PreviewJointState(pose, now);
        js.seq = seq;
        lcm->publish(channels::kJointState, &js);
        if (hardware) {
          js.source = joint_state_t::SOURCE_HARDWARE;
          lcm->publish(channels::kJointState, &js);
        }
        sim_truth_t t = PreviewTruth(pose, now);
        t.seq = seq++;
        lcm->publish(channels::kSimTruth, &t);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    });
  }
  ~PosePublisher() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Leaves the pictures for a look when a test failed, removes them otherwise.
class TempDirCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (::testing::UnitTest::GetInstance()->Passed()) {
      fs::remove_all(TempDir());
    } else {
      std::cerr << "pictures kept in " << TempDir() << "\n";
    }
  }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new TempDirCleanup);

const RobotKinematics& Kin() {
  static const RobotKinematics kin(LoadRobotDescription(HEXAPOD_DEFAULT_CONFIG));
  return kin;
}

// Pixels of the hardware robot's orange (hue between red and yellow, clearly saturated).
int OrangePixels(const Image& img) {
  int n = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    const int r = img.rgb[i], g = img.rgb[i + 1], b = img.rgb[i + 2];
    if (r > 100 && r * 10 > g * 14 && g * 10 > b * 15) ++n;
  }
  return n;
}

TEST(HexapodViewTest, HelpListsTheFlags) {
  const hexapod::test::RunResult r = RunProcess({kView, "--help"});
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* flag : {"--lcm-url", "--config", "--screenshot", "--after", "--width",
                           "--height", "--preview", "--view"}) {
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  }
}

TEST(HexapodViewTest, BadFlagsFailWithAMessage) {
  for (const std::vector<std::string>& argv : {std::vector<std::string>{kView, "--bogus"},
                                               {kView, "--width", "0"},
                                               {kView, "--after", "1"},
                                               {kView, "--preview", "moonwalk"},
                                               {kView, "--view", "sky"}}) {
    const hexapod::test::RunResult r = RunProcess(argv);
    EXPECT_NE(r.status, 0) << argv[1];
    EXPECT_FALSE(r.err.empty() && r.out.empty()) << argv[1];
  }
}

TEST(HexapodViewTest, BadConfigFailsNamingTheKey) {
  std::string toml = Slurp(HEXAPOD_DEFAULT_CONFIG);
  const size_t at = toml.find("L1 = 0.100");
  ASSERT_NE(at, std::string::npos);
  toml.replace(at, 10, "L1 = -0.10");
  const std::string path = (TempDir() / "bad.toml").string();
  std::ofstream(path) << toml;
  const hexapod::test::RunResult r = RunProcess({kView, "--config", path, "--screenshot", "x.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("L1"), std::string::npos) << r.err;
}

TEST(HexapodViewTest, BadTerrainFailsNamingFileKeyAndValue) {
  const std::string path = (TempDir() / "bad_terrain.toml").string();
  std::ofstream(path) << "[[box]]\ncenter = [0, 0, 0]\nsize = [1, -2, 1]\n";
  const hexapod::test::RunResult r =
      RunProcess({kView, "--terrain", path, "--screenshot", "x.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(path + ": key 'box[0].size': element 1 must be > 0, got -2"),
            std::string::npos)
      << r.err;
}

TEST(HexapodViewTest, TerrainIsDrawn) {
  // The same preview on flat ground, before a step, before rough ground and on a slope: the
  // terrain changes the picture, and the step's wood colour appears.
  Xvfb x;
  ASSERT_FALSE(x.display().empty());
  auto shot = [&](const std::string& name, const std::string& terrain) {
    const std::string path = (TempDir() / (name + ".png")).string();
    // From above the robot's back, looking along +x: the courses start ahead of it.
    std::vector<std::string> argv = {
        kView,         "--preview",    "home",       "--screenshot", path,        "--after",
        "0",           "--no-overlay", "--width",    "320",          "--height",  "240",
        "--elevation", "55",           "--distance", "2.2",          "--azimuth", "-120"};
    if (!terrain.empty()) {
      argv.push_back("--terrain");
      argv.push_back(std::string(HEXAPOD_SOURCE_DIR) + "/missions/terrain/" + terrain);
    }
    const hexapod::test::RunResult r =
        RunProcess(argv, {"DISPLAY=" + x.display(), kNoThirdPartyLeaks});
    EXPECT_EQ(r.status, 0) << r.err;
    return ReadPng(path);
  };
  const Image flat = shot("flat", ""), step = shot("step", "step.toml");
  const Image rough = shot("rough", "rough.toml"), slope = shot("slope", "slope.toml");
  // Wood: red well above blue, as the box colour (0.62, 0.52, 0.40) lit.
  auto wood = [](const Image& im) {
    int n = 0;
    for (int y = 0; y < im.height; ++y) {
      for (int x = 0; x < im.width; ++x) {
        const uint8_t* p = im.Pixel(x, y);
        if (p[0] > p[2] + 40 && p[1] > p[2] + 15) ++n;
      }
    }
    return n;
  };
  std::cout << "differing from flat: step " << FractionDiffering(step, flat, 24) << ", rough "
            << FractionDiffering(rough, flat, 24) << ", slope "
            << FractionDiffering(slope, flat, 24) << "; wood pixels: flat " << wood(flat)
            << ", step " << wood(step) << "\n";
  EXPECT_GT(FractionDiffering(step, flat, 24), 0.02);
  EXPECT_GT(FractionDiffering(rough, flat, 24), 0.02);
  EXPECT_GT(FractionDiffering(slope, flat, 24), 0.02);
  EXPECT_GT(wood(step), 200);
  EXPECT_LT(wood(flat), 20);
}

TEST(HexapodViewTest, ScreenshotShowsThePublishedPoseAndFollowsIt) {
  Xvfb x;
  ASSERT_FALSE(x.display().empty()) << "Xvfb did not start (scripts/install-deps.sh installs it)";
  const std::vector<std::string> env = {"DISPLAY=" + x.display(), kNoThirdPartyLeaks};
  auto shoot = [&](const std::string& name, std::vector<std::string> extra = {}) {
    const std::string path = (TempDir() / name).string();
    std::vector<std::string> argv = {kView, "--lcm-url", kUrl,  "--screenshot", path, "--after",
                                     "1.0", "--width",   "480", "--height",     "320"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const hexapod::test::RunResult r = RunProcess(argv, env);
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    return path;
  };

  // Nothing on the bus: the ground and sky only; --require-robot refuses to write.
  const Image empty = ReadPng(shoot("empty.png", {"--no-overlay"}));
  const std::string refused = (TempDir() / "refused.png").string();
  const hexapod::test::RunResult r =
      RunProcess({kView, "--lcm-url", kUrl, "--screenshot", refused, "--after", "0.3",
                  "--require-robot", "--width", "64", "--height", "64"},
                 env);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_FALSE(fs::exists(refused));

  Image a, b, a_overlay, twin;
  {
    PosePublisher pub(MakePreview(Kin(), "home"), false);
    a = ReadPng(shoot("a.png", {"--no-overlay"}));
    a_overlay = ReadPng(shoot("a_overlay.png"));
  }
  {
    PosePublisher pub(MakePreview(Kin(), "forward"), false);
    b = ReadPng(shoot("b.png", {"--no-overlay"}));
  }
  {
    PosePublisher pub(MakePreview(Kin(), "home"), true);
    twin = ReadPng(shoot("twin.png", {"--no-overlay", "--distance", "1.4"}));
  }
  ASSERT_EQ(a.width, 480);
  ASSERT_EQ(a.height, 320);

  std::cout << "distinct colours: empty " << DistinctColours(empty) << ", pose A "
            << DistinctColours(a) << "; differing pixels: A vs empty "
            << FractionDiffering(a, empty, 24) << ", A vs B " << FractionDiffering(a, b, 24)
            << ", A vs A+overlay " << FractionDiffering(a, a_overlay, 24) << "; orange pixels: A "
            << OrangePixels(a) << ", twin " << OrangePixels(twin) << "\n";
  // Not blank: a rendered, shaded scene has many colours (a cleared buffer has one).
  EXPECT_GT(DistinctColours(empty), 20);
  EXPECT_GT(DistinctColours(a), 200);
  // The robot is there: at 0.95 m it covers well over 3% of the picture (about 15% here).
  EXPECT_GT(FractionDiffering(a, empty, 24), 0.03);
  // A different pose gives a different picture (the tilted body moves most of the robot).
  EXPECT_GT(FractionDiffering(a, b, 24), 0.02);
  // The overlay draws text over the scene.
  EXPECT_GT(FractionDiffering(a, a_overlay, 24), 0.01);
  // Sim and hardware together: the hardware robot is drawn, in its own colour.
  EXPECT_LT(OrangePixels(a), 20);  // a few edge pixels of the red dot blend into orange
  EXPECT_GT(OrangePixels(twin), 500);
}

TEST(HexapodViewTest, GarbageOnTheBusIsCountedAndNeverDrawn) {
  Xvfb x;
  ASSERT_FALSE(x.display().empty());
  std::atomic<bool> stop{false};
  std::thread pub([&] {
    std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(kUrl));
    const PreviewPose home = MakePreview(Kin(), "home");
    const std::string junk = "not an LCM message";
    while (!stop) {
      joint_state_t good = PreviewJointState(home, bus::WallTimeMicros());
      lcm->publish(channels::kJointState, &good);
      joint_state_t nan = good;
      nan.position[4] = std::nan("");
      lcm->publish(channels::kJointState, &nan);
      lcm->publish(channels::kSimTruth, junk.data(), static_cast<unsigned>(junk.size()));
      lcm->publish(channels::kJointCmd, junk.data(), static_cast<unsigned>(junk.size()));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  const std::string path = (TempDir() / "garbage.png").string();
  const hexapod::test::RunResult r =
      RunProcess({kView, "--lcm-url", kUrl, "--screenshot", path, "--after", "1.0",
                  "--require-robot", "--width", "320", "--height", "240"},
                 {"DISPLAY=" + x.display(), kNoThirdPartyLeaks});
  stop = true;
  pub.join();
  ASSERT_EQ(r.status, 0) << r.err;
  // The viewer reports how many it rejected: three bad messages per good one here.
  const size_t at = r.err.find("rejected ");
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_GT(std::stol(r.err.substr(at + 9)), 20) << r.err;
  EXPECT_NE(r.err.find("commands 0"), std::string::npos) << r.err;
  EXPECT_GT(DistinctColours(ReadPng(path)), 200);
}

TEST(HexapodViewTest, PreviewNeedsNoBus) {
  Xvfb x;
  ASSERT_FALSE(x.display().empty());
  const std::string path = (TempDir() / "preview.png").string();
  const hexapod::test::RunResult r =
      RunProcess({kView, "--preview", "combo", "--screenshot", path, "--after", "0",
                  "--require-robot", "--width", "320", "--height", "240"},
                 {"DISPLAY=" + x.display(), kNoThirdPartyLeaks});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(DistinctColours(ReadPng(path)), 200);
}

}  // namespace
}  // namespace hexapod::viewer
