// Tests bus/auth.{h,cpp}: signing and verifying commands, every reason a message is refused.

#include "bus/auth.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "hexapod/joint_cmd_t.hpp"
#include "hexapod/teleop_cmd_t.hpp"
#include "tests/support/sample_messages.h"

namespace hexapod::bus {
namespace {

constexpr int64_t kNow = 1'800'000'000'000'000;  // some wall time, µs
constexpr int64_t kWindow = 2'000'000;
const std::string kChannel = "HEXAPOD_TELEOP";

teleop_cmd_t Signed(Signer& s, int64_t now = kNow, const std::string& channel = kChannel) {
  teleop_cmd_t m = test::Sample<teleop_cmd_t>();
  s.Sign(&m, channel, now);
  return m;
}

TEST(AuthTest, ASignedMessageVerifiesAndStillDecodesAsAnOrdinaryOne) {
  const AuthKey key = AuthKey::Generate();
  Signer signer(key, kNow - 10);
  Verifier verifier(key, kWindow);
  const teleop_cmd_t m = Signed(signer);
  EXPECT_EQ(verifier.Verify(m, kChannel, m.sender, kNow), AuthVerdict::kOk);
  teleop_cmd_t decoded;
  const std::vector<uint8_t> bytes = test::Encode(m);
  ASSERT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  EXPECT_EQ(decoded.sender, m.sender);
  EXPECT_EQ(decoded.auth_key_id, key.id());
}

TEST(AuthTest, EachReasonForRefusingIsTold) {
  const AuthKey key = AuthKey::Generate();
  Signer signer(key, kNow - 10);
  Verifier verifier(key, kWindow);
  const teleop_cmd_t first = Signed(signer);
  ASSERT_EQ(verifier.Verify(first, kChannel, first.sender, kNow), AuthVerdict::kOk);

  EXPECT_EQ(verifier.Verify(test::Sample<teleop_cmd_t>(), kChannel, "x", kNow),
            AuthVerdict::kUnsigned);
  Signer other(AuthKey::Generate(), kNow);
  const teleop_cmd_t foreign = Signed(other);
  EXPECT_EQ(verifier.Verify(foreign, kChannel, foreign.sender, kNow), AuthVerdict::kWrongKey);
  teleop_cmd_t flipped = Signed(signer, kNow + 1);
  flipped.walk_m[0] += 1e-9;  // one changed field: the tag no longer matches
  EXPECT_EQ(verifier.Verify(flipped, kChannel, flipped.sender, kNow + 1), AuthVerdict::kBadTag);
  const teleop_cmd_t elsewhere = Signed(signer, kNow + 2, "HEXAPOD_JOINT_CMD");
  EXPECT_EQ(verifier.Verify(elsewhere, kChannel, elsewhere.sender, kNow + 2),
            AuthVerdict::kBadTag);  // signed for another channel
  EXPECT_EQ(verifier.Verify(first, kChannel, first.sender, kNow + 3), AuthVerdict::kReplayed);
  const teleop_cmd_t earlier = Signed(signer, kNow + 5);
  const teleop_cmd_t later = Signed(signer, kNow + 10);  // delivered first
  ASSERT_EQ(verifier.Verify(later, kChannel, later.sender, kNow + 10), AuthVerdict::kOk);
  EXPECT_EQ(verifier.Verify(earlier, kChannel, earlier.sender, kNow + 11),
            AuthVerdict::kOutOfOrder);
  Signer recorder(key, kNow - 4 * kWindow);  // a recording made a while ago
  const teleop_cmd_t old = Signed(recorder, kNow - 3 * kWindow);
  EXPECT_EQ(verifier.Verify(old, kChannel, "fresh-sender", kNow), AuthVerdict::kStale);
}

TEST(AuthTest, TheReplayStateFollowsEveryAcceptedMessage) {
  // pymavlink #961 compared every packet with the stream's first timestamp only: a recording
  // of later packets then passed. Here every accepted counter moves the state on.
  const AuthKey key = AuthKey::Generate();
  Signer signer(key, kNow);
  Verifier verifier(key, kWindow);
  std::vector<teleop_cmd_t> sent;
  for (int i = 0; i < 100; ++i) {
    sent.push_back(Signed(signer, kNow + i * 20'000));
    ASSERT_EQ(verifier.Verify(sent.back(), kChannel, sent.back().sender, kNow + i * 20'000),
              AuthVerdict::kOk);
  }
  for (int i = 0; i < 100; ++i) {
    const AuthVerdict v = verifier.Verify(sent[i], kChannel, sent[i].sender, kNow + 2'000'000);
    EXPECT_TRUE(v == AuthVerdict::kReplayed || v == AuthVerdict::kOutOfOrder) << i;
  }
}

TEST(AuthTest, ARestartedSenderIsANewEpochAndTheOldSessionIsAReplay) {
  const AuthKey key = AuthKey::Generate();
  Verifier verifier(key, kWindow);
  Signer before(key, kNow - 1000);
  const teleop_cmd_t a = Signed(before, kNow);
  ASSERT_EQ(verifier.Verify(a, kChannel, a.sender, kNow), AuthVerdict::kOk);
  Signer after(key, kNow + 500);  // restarted: its counter starts again from the wall clock
  const teleop_cmd_t b = Signed(after, kNow + 600);
  EXPECT_EQ(verifier.Verify(b, kChannel, b.sender, kNow + 600), AuthVerdict::kOk);
  const teleop_cmd_t from_before = Signed(before, kNow + 700);
  EXPECT_EQ(verifier.Verify(from_before, kChannel, from_before.sender, kNow + 700),
            AuthVerdict::kOldEpoch);
}

TEST(AuthTest, KeyFilesAreWrittenAndReadBackAndAnOpenOneIsRefused) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / ("key_" + std::to_string(getpid()));
  const AuthKey key = AuthKey::Generate();
  std::ofstream(path) << key.ToFileText();
  ::chmod(path.c_str(), 0644);
  EXPECT_THROW(AuthKey::Load(path), std::runtime_error);  // readable by others
  ::chmod(path.c_str(), 0600);
  EXPECT_EQ(AuthKey::Load(path).id(), key.id());
  std::ofstream(path) << "hexapod-key 1 nothex\n";
  EXPECT_THROW(AuthKey::Load(path), std::runtime_error);
  fs::remove(path);
  EXPECT_THROW(AuthKey::Load(path), std::runtime_error);
  EXPECT_NE(key.ToFileText().find("hexapod-key 1 "), std::string::npos);
}

}  // namespace
}  // namespace hexapod::bus
