#pragma once

// Signed commands: with a shared key, teleop signs HEXAPOD_TELEOP and the controller signs
// HEXAPOD_JOINT_CMD; the controller, the simulator and the servo driver verify and drop what
// fails, counting why. The signature travels in the message's own auth_* fields, so plain LCM
// tools (lcm-spy, the logger, export, replay) read signed traffic as they read any other.
//
//   tag = HMAC-SHA512-256(key, encoding of the message with auth_tag zeroed || channel)
//
// (libsodium's crypto_auth). A signer has an epoch (its start, wall clock, µs: a restart is a
// new epoch) and a counter that rises with every message (the wall clock in µs, never
// repeated). A verifier keeps, per sender, the epoch and the last counters it accepted:
// - the counter must be within `window` of the verifier's own wall clock (a recording is
//   stale however far back it goes, also for a sender never seen before);
// - within an epoch it must rise (a repeat is a replay, a lower one is out of order);
// - a new epoch must be later than the one it replaces (an old session is a replay).
// Learnt from MAVLink 2 signing's bugs: the replay state is updated with every accepted
// message (pymavlink #961 checked only against the first), and a missing key with
// `--auth required` stops the start-up (PX4 #26813 signed nothing when the key was missing).

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hexapod::bus {

class AuthKey {
 public:
  static constexpr size_t kBytes = 32;
  /// A new random key.
  static AuthKey Generate();
  /// Reads a key file written by ToFileText ("hexapod-key 1 <64 hex digits>"). Throws
  /// std::runtime_error naming the file when it cannot be read, is not a key, or can be read
  /// by other users (its mode must be 0600 or stricter).
  static AuthKey Load(const std::string& path);
  std::string ToFileText() const;
  /// The key's public id: the first 8 bytes of its BLAKE2b hash (the key is never sent).
  int64_t id() const { return id_; }
  const std::array<uint8_t, kBytes>& bytes() const { return bytes_; }

 private:
  explicit AuthKey(const std::array<uint8_t, kBytes>& bytes);
  std::array<uint8_t, kBytes> bytes_{};
  int64_t id_ = 0;
};

/// The tag of `bytes` (the message with its tag zeroed) on `channel`.
std::array<uint8_t, 32> AuthTag(const AuthKey& key, const std::vector<uint8_t>& bytes,
                                const std::string& channel);

enum class AuthVerdict {
  kOk,
  kUnsigned,
  kWrongKey,
  kBadTag,
  kStale,
  kReplayed,
  kOutOfOrder,
  kOldEpoch
};
/// "unsigned", "wrong_key", "bad_tag", "stale", "replayed", "out_of_order", "old_epoch".
const char* AuthVerdictName(AuthVerdict verdict);

/// Signs one sender's messages (teleop_cmd_t or joint_cmd_t: anything with auth_* fields).
class Signer {
 public:
  Signer(AuthKey key, int64_t epoch_us) : key_(std::move(key)), epoch_us_(epoch_us) {}
  /// Fills msg's auth fields for `channel` at wall time `now_us`.
  template <class T>
  void Sign(T* msg, const std::string& channel, int64_t now_us) {
    counter_ = std::max(now_us, counter_ + 1);
    msg->auth_key_id = key_.id();
    msg->auth_epoch = epoch_us_;
    msg->auth_counter = counter_;
    const std::array<uint8_t, 32> tag = AuthTag(key_, Unsigned(*msg), channel);
    std::copy(tag.begin(), tag.end(), msg->auth_tag);
  }
  /// The encoding of msg with its tag zeroed: what the tag covers.
  template <class T>
  static std::vector<uint8_t> Unsigned(T msg) {
    std::fill(std::begin(msg.auth_tag), std::end(msg.auth_tag), 0);
    std::vector<uint8_t> bytes(msg.getEncodedSize());
    msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    return bytes;
  }

 private:
  AuthKey key_;
  int64_t epoch_us_;
  int64_t counter_ = 0;
};

/// How far a signed message's counter (the signer's wall clock) may be from the receiver's:
/// the hosts' clocks must agree this well (NTP does on a LAN).
inline constexpr int64_t kAuthWindowUs = 2'000'000;

class Verifier {
 public:
  Verifier(AuthKey key, int64_t window_us)
      : key_(std::move(key)), key_id_(key_->id()), window_us_(window_us) {}
  /// Checks all but the tag, for a replay of a log without its key: a forged tag under the
  /// right key id passes here, nothing else does.
  static Verifier WithoutTags(int64_t key_id, int64_t window_us) {
    return Verifier(std::nullopt, key_id, window_us);
  }
  /// The verdict on a message of `sender` (the teleop sender, the controller id) received
  /// on `channel` at wall time `now_us`. Only kOk changes the replay state.
  template <class T>
  AuthVerdict Verify(const T& msg, const std::string& channel, const std::string& sender,
                     int64_t now_us) {
    bool zero_tag = true;
    for (uint8_t b : msg.auth_tag) zero_tag = zero_tag && b == 0;
    if (zero_tag && msg.auth_key_id == 0) return AuthVerdict::kUnsigned;
    if (msg.auth_key_id != key_id_) return AuthVerdict::kWrongKey;
    if (key_ && !TagMatches(Signer::Unsigned(msg), channel, msg.auth_tag))
      return AuthVerdict::kBadTag;
    return CheckOrder(sender, msg.auth_epoch, msg.auth_counter, now_us);
  }

 private:
  static constexpr size_t kRecent = 64;  // counters remembered per sender (replay detection)
  struct Stream {
    int64_t epoch = 0;
    int64_t last = 0;
    std::deque<int64_t> recent;
  };
  Verifier(std::optional<AuthKey> key, int64_t key_id, int64_t window_us)
      : key_(std::move(key)), key_id_(key_id), window_us_(window_us) {}
  bool TagMatches(const std::vector<uint8_t>& bytes, const std::string& channel,
                  const uint8_t (&tag)[32]) const;
  AuthVerdict CheckOrder(const std::string& sender, int64_t epoch, int64_t counter, int64_t now_us);

  std::optional<AuthKey> key_;
  int64_t key_id_;
  int64_t window_us_;
  std::map<std::string, Stream> streams_;
};

}  // namespace hexapod::bus
