#include "bus/auth.h"

#include <sodium.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hexapod::bus {
namespace {

void InitSodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
}

constexpr const char* kFileMagic = "hexapod-key 1";

}  // namespace

AuthKey::AuthKey(const std::array<uint8_t, kBytes>& bytes) : bytes_(bytes) {
  uint8_t hash[crypto_generichash_BYTES];
  crypto_generichash(hash, sizeof hash, bytes_.data(), bytes_.size(), nullptr, 0);
  uint64_t id = 0;
  for (int i = 0; i < 8; ++i) id = (id << 8) | hash[i];
  id_ = static_cast<int64_t>(id | 1);  // never 0: 0 is "unsigned"
}

AuthKey AuthKey::Generate() {
  InitSodium();
  std::array<uint8_t, kBytes> b;
  crypto_auth_keygen(b.data());
  return AuthKey(b);
}

std::string AuthKey::ToFileText() const {
  char hex[2 * kBytes + 1];
  sodium_bin2hex(hex, sizeof hex, bytes_.data(), bytes_.size());
  return std::string(kFileMagic) + " " + hex + "\n";
}

AuthKey AuthKey::Load(const std::string& path) {
  InitSodium();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw std::runtime_error(path + ": cannot read the key file");
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%03o", static_cast<unsigned>(st.st_mode & 0777));
    throw std::runtime_error(path + ": key file mode " + mode + " lets others read it: chmod 600 " +
                             path);
  }
  std::ifstream in(path);
  std::string magic1, magic2, hex;
  in >> magic1 >> magic2 >> hex;
  if (!in || magic1 + " " + magic2 != kFileMagic || hex.size() != 2 * kBytes) {
    throw std::runtime_error(path + ": not a hexapod key file (make one with hexapod-key new)");
  }
  std::array<uint8_t, kBytes> b{};
  size_t len = 0;
  if (sodium_hex2bin(b.data(), b.size(), hex.c_str(), hex.size(), nullptr, &len, nullptr) != 0 ||
      len != kBytes) {
    throw std::runtime_error(path + ": the key is not 64 hexadecimal digits");
  }
  return AuthKey(b);
}

std::array<uint8_t, 32> AuthTag(const AuthKey& key, const std::vector<uint8_t>& bytes,
                                const std::string& channel) {
  static_assert(crypto_auth_BYTES == 32 && crypto_auth_KEYBYTES == AuthKey::kBytes);
  crypto_auth_hmacsha512256_state state;
  crypto_auth_hmacsha512256_init(&state, key.bytes().data(), key.bytes().size());
  crypto_auth_hmacsha512256_update(&state, bytes.data(), bytes.size());
  crypto_auth_hmacsha512256_update(&state, reinterpret_cast<const uint8_t*>(channel.data()),
                                   channel.size());
  std::array<uint8_t, 32> tag;
  crypto_auth_hmacsha512256_final(&state, tag.data());
  return tag;
}

const char* AuthVerdictName(AuthVerdict v) {
  switch (v) {
    case AuthVerdict::kOk:
      return "ok";
    case AuthVerdict::kUnsigned:
      return "unsigned";
    case AuthVerdict::kWrongKey:
      return "wrong_key";
    case AuthVerdict::kBadTag:
      return "bad_tag";
    case AuthVerdict::kStale:
      return "stale";
    case AuthVerdict::kReplayed:
      return "replayed";
    case AuthVerdict::kOutOfOrder:
      return "out_of_order";
    case AuthVerdict::kOldEpoch:
      return "old_epoch";
  }
  return "?";
}

bool Verifier::TagMatches(const std::vector<uint8_t>& bytes, const std::string& channel,
                          const uint8_t (&tag)[32]) const {
  const std::array<uint8_t, 32> expected = AuthTag(*key_, bytes, channel);
  return crypto_verify_32(expected.data(), tag) == 0;  // constant time
}

AuthVerdict Verifier::CheckOrder(const std::string& sender, int64_t epoch, int64_t counter,
                                 int64_t now_us) {
  if (counter < now_us - window_us_ || counter > now_us + window_us_) return AuthVerdict::kStale;
  auto it = streams_.find(sender);
  if (it != streams_.end()) {
    Stream& s = it->second;
    if (epoch < s.epoch) return AuthVerdict::kOldEpoch;
    if (epoch == s.epoch) {
      if (std::find(s.recent.begin(), s.recent.end(), counter) != s.recent.end())
        return AuthVerdict::kReplayed;
      if (counter <= s.last) return AuthVerdict::kOutOfOrder;
    } else {
      s = Stream{};  // the sender restarted: a new epoch
    }
  }
  Stream& s = streams_[sender];
  s.epoch = epoch;
  s.last = counter;
  s.recent.push_back(counter);
  if (s.recent.size() > kRecent) s.recent.pop_front();
  return AuthVerdict::kOk;
}

}  // namespace hexapod::bus
