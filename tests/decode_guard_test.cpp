// Tests lcmtypes/guard_decode.pl, the bounds checks added to lcm-gen's decoders, and
// bus/decode.h, the one decode entry every process uses.
//
// For every message type (and tests/lcmtypes/probe_t, which has every shape of string, array
// and nested type lcm-gen can emit), every 4-byte window of a valid encoding is overwritten
// with INT_MIN, -1, 0, INT_MAX and 2^30. The decoder must then return an error, or a message
// that encodes back to exactly the bytes it consumed. It must never crash, throw or read
// outside the buffer (the sanitizer build checks the reads).
//
// The same file is also built against lcm-gen's unguarded headers (HEXAPOD_UNGUARDED_DECODE,
// test decode_guard_unguarded_test): there the sweep must find failures, run in child
// processes, which shows that the sweep can fail and that the guard is what passes it.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hexapod_test/probe_t.hpp"
#include "tests/support/sample_messages.h"
#ifndef HEXAPOD_UNGUARDED_DECODE
#include "bus/decode.h"
#endif

namespace hexapod::test {

// The probe type's sample: every shape filled in.
template <>
hexapod_test::probe_t Sample() {
  hexapod_test::probe_t m{};
  m.label = "probe";
  m.fixed_names[0] = std::string(1, 'a');  // not = "a": GCC 12's false -Wrestrict (PR 105651)
  m.fixed_names[1] = "bc";
  m.n = 2;
  m.m = 3;
  m.counts = {5, 6};
  m.grid = {{1, 2, 3}, {4, 5, 6}};
  m.rows = {{1, 2, 3}, {4, 5, 6}};
  m.names = {"x", "yy", "zzz"};
  m.one.name = "one";
  m.one.num_values = 2;
  m.one.values = {1, 2};
  m.many.resize(2);
  for (auto& inner : m.many) {
    inner.name = "in";
    inner.num_values = 1;
    inner.values = {3};
  }
  m.pair[0].name = std::string(1, 'p');
  m.pair[1].num_values = 1;
  m.pair[1].values = {4};
  m.flags = {1, 0, 1};
  m.blob = {9, 8};
  return m;
}
}  // namespace hexapod::test

namespace hexapod::decode_guard_test {
namespace {

using test::Encode;
using test::Sample;

constexpr int32_t kBoundaries[] = {INT32_MIN, -1, 0, INT32_MAX, 1 << 30};

// Writes v big-endian (LCM's byte order) at `at`.
void Overwrite(std::vector<uint8_t>* buf, size_t at, int32_t v) {
  const auto u = static_cast<uint32_t>(v);
  for (int i = 0; i < 4; ++i) (*buf)[at + i] = static_cast<uint8_t>(u >> (24 - 8 * i));
}

// What one decode of damaged bytes did.
enum class Outcome {
  kKept,        // an error, or a message that encodes back to exactly the bytes it consumed
  kWrongBytes,  // a message that encodes to other bytes, or claimed more bytes than it had
  kThrew,       // an exception (the guarded decoders never throw)
  kCrashed,     // killed by a signal (only seen in a child process)
};

template <class T>
Outcome Decode(const std::vector<uint8_t>& bytes) {
  T msg{};
  int used = -1;
  try {
    used = msg.decode(bytes.data(), 0, static_cast<int>(bytes.size()));
  } catch (...) {
    return Outcome::kThrew;
  }
  if (used < 0) return Outcome::kKept;
  if (used > static_cast<int>(bytes.size())) return Outcome::kWrongBytes;
  const std::vector<uint8_t> again = Encode(msg);
  return again == std::vector<uint8_t>(bytes.begin(), bytes.begin() + used) ? Outcome::kKept
                                                                            : Outcome::kWrongBytes;
}

// Runs `decode` in a child process. The child's address space is capped, so that an
// unguarded decoder's multi-gigabyte resize or copy fails at once (as bad_alloc, kThrew)
// instead of filling the machine's memory; a read outside the buffer still kills it.
template <class F>
Outcome InChild(F&& decode) {
  const pid_t pid = fork();
  if (pid == 0) {
    const rlimit cap{256 << 20, 256 << 20};
    setrlimit(RLIMIT_AS, &cap);
    _exit(static_cast<int>(decode()));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? static_cast<Outcome>(WEXITSTATUS(status)) : Outcome::kCrashed;
}

struct SweepResult {
  int cases = 0;
  int wrong_bytes = 0;
  int threw = 0;
  int crashed = 0;
  std::string first_failure;
  int failures() const { return wrong_bytes + threw + crashed; }
};

template <class T>
SweepResult SweepBoundaries(bool in_child) {
  const std::vector<uint8_t> valid = Encode(Sample<T>());
  SweepResult r;
  for (size_t at = 0; at + 4 <= valid.size(); ++at) {
    for (int32_t v : kBoundaries) {
      std::vector<uint8_t> bytes = valid;
      Overwrite(&bytes, at, v);
      ++r.cases;
      const Outcome o = in_child ? InChild([&] { return Decode<T>(bytes); }) : Decode<T>(bytes);
      if (o == Outcome::kKept) continue;
      if (r.failures() == 0)
        r.first_failure = "byte " + std::to_string(at) + " = " + std::to_string(v);
      r.wrong_bytes += o == Outcome::kWrongBytes;
      r.threw += o == Outcome::kThrew;
      r.crashed += o == Outcome::kCrashed;
    }
  }
  return r;
}

#ifndef HEXAPOD_UNGUARDED_DECODE

template <class T>
void ExpectBoundariesSafe() {
  const SweepResult r = SweepBoundaries<T>(false);
  EXPECT_GT(r.cases, 0);
  EXPECT_EQ(r.failures(), 0) << T::getTypeName() << ": first at " << r.first_failure;
}

TEST(DecodeGuardTest, EveryWindowAtEveryBoundaryIsRejectedOrDecodesExactly) {
  ExpectBoundariesSafe<gamepad_t>();
  ExpectBoundariesSafe<teleop_cmd_t>();
  ExpectBoundariesSafe<joint_cmd_t>();
  ExpectBoundariesSafe<joint_state_t>();
  ExpectBoundariesSafe<gait_status_t>();
  ExpectBoundariesSafe<gait_config_t>();
  ExpectBoundariesSafe<imu_t>();
  ExpectBoundariesSafe<gps_t>();
  ExpectBoundariesSafe<sim_truth_t>();
  ExpectBoundariesSafe<servo_status_t>();
  ExpectBoundariesSafe<sim_status_t>();
  ExpectBoundariesSafe<twin_divergence_t>();
  ExpectBoundariesSafe<sim_settings_t>();
  ExpectBoundariesSafe<hexapod_test::probe_t>();
}

TEST(DecodeGuardTest, TheReportedDatagramIsRefused) {
  // The crash that was found: a teleop command whose sender length is INT_MIN.
  std::vector<uint8_t> bytes = Encode(Sample<teleop_cmd_t>());
  Overwrite(&bytes, 8 + 8 + 8, INT32_MIN);  // hash, utime, seq, then the sender's length
  teleop_cmd_t msg;
  EXPECT_EQ(bus::DecodeMessage(bytes.data(), static_cast<int64_t>(bytes.size()), &msg),
            bus::DecodeStatus::kMalformed);
}

TEST(DecodeGuardTest, EveryTruncationIsRejected) {
  const std::vector<uint8_t> valid = Encode(Sample<hexapod_test::probe_t>());
  for (size_t size = 0; size < valid.size(); ++size) {
    hexapod_test::probe_t msg;
    EXPECT_EQ(bus::DecodeMessage(valid.data(), static_cast<int64_t>(size), &msg),
              bus::DecodeStatus::kMalformed)
        << "size " << size;
  }
}

TEST(DecodeGuardTest, AStringWithoutItsTerminatorIsRejected) {
  std::vector<uint8_t> bytes = Encode(Sample<teleop_cmd_t>());
  const size_t sender_end = 8 + 8 + 8 + 4 + Sample<teleop_cmd_t>().sender.size();
  ASSERT_EQ(bytes[sender_end], 0);
  bytes[sender_end] = 'x';
  teleop_cmd_t msg;
  EXPECT_EQ(bus::DecodeMessage(bytes.data(), static_cast<int64_t>(bytes.size()), &msg),
            bus::DecodeStatus::kMalformed);
}

TEST(DecodeGuardTest, DecodeMessageNamesEachOutcome) {
  const std::vector<uint8_t> valid = Encode(Sample<joint_cmd_t>());
  joint_cmd_t msg;
  EXPECT_EQ(bus::DecodeMessage(valid.data(), static_cast<int64_t>(valid.size()), &msg),
            bus::DecodeStatus::kOk);
  EXPECT_EQ(msg.teleop_sender, "teleop-script");
  std::vector<uint8_t> longer = valid;
  longer.push_back(0);
  EXPECT_EQ(bus::DecodeMessage(longer.data(), static_cast<int64_t>(longer.size()), &msg),
            bus::DecodeStatus::kTrailingBytes);
  EXPECT_EQ(bus::DecodeMessage(valid.data(), bus::kMaxMessageBytes + 1, &msg),
            bus::DecodeStatus::kOversize);
  EXPECT_EQ(bus::DecodeMessage<joint_cmd_t>(nullptr, 10, &msg), bus::DecodeStatus::kMalformed);
  gait_status_t other;
  EXPECT_EQ(bus::DecodeMessage(valid.data(), static_cast<int64_t>(valid.size()), &other),
            bus::DecodeStatus::kMalformed);
  EXPECT_STREQ(bus::DecodeStatusName(bus::DecodeStatus::kTrailingBytes), "trailing_bytes");
}

TEST(DecodeGuardTest, TheGuardScriptRefusesASiteItDoesNotRecognise) {
  // A future lcm-gen that decodes a string another way must stop the build, not pass unguarded.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("guard_test_" + std::to_string(getpid()));
  fs::create_directories(dir / "in");
  std::ofstream(dir / "in" / "odd_t.hpp")
      << "    if(__x_len__ >= maxlen - pos) return -1;\n"
         "    this->x.assign(((const char*)buf) + offset + pos, __x_len__ - 1);\n";
  const std::string script = std::string(HEXAPOD_SOURCE_DIR) + "/lcmtypes/guard_decode.pl";
  const std::string cmd = "perl " + script + " " + (dir / "in").string() + " " +
                          (dir / "out").string() + " 2>/dev/null";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_FALSE(fs::exists(dir / "out" / "odd_t.hpp"));
  fs::remove_all(dir);
}

#else  // HEXAPOD_UNGUARDED_DECODE

TEST(DecodeGuardUnguardedTest, TheSweepFindsLcmGensUnguardedDecodersUnsafe) {
  // Unsafe, not merely lax: each type has cases that throw or crash, not only wrong bytes.
  const SweepResult teleop = SweepBoundaries<teleop_cmd_t>(true);
  EXPECT_GT(teleop.threw + teleop.crashed, 0) << "lcm-gen's teleop_cmd_t decoder was safe";
  const SweepResult probe = SweepBoundaries<hexapod_test::probe_t>(true);
  EXPECT_GT(probe.threw + probe.crashed, 0) << "lcm-gen's probe_t decoder was safe";
  for (const auto& [name, r] : {std::pair{"teleop_cmd_t", teleop}, std::pair{"probe_t", probe}}) {
    std::printf("unguarded %s: %d cases: %d threw, %d crashed, %d wrong bytes (first: %s)\n", name,
                r.cases, r.threw, r.crashed, r.wrong_bytes, r.first_failure.c_str());
  }
}

#endif

}  // namespace
}  // namespace hexapod::decode_guard_test
