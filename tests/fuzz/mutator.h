#pragma once

// Hostile variants of a valid encoded message, for the bus fuzzer and the tests: the kinds of
// damage a LAN, a buggy peer or an attacker produce. Pure: a seeded generator, no I/O.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace hexapod::fuzz {

enum class Mutation {
  kBoundary,     // a 4-byte window set to INT_MIN, -1, 0, INT_MAX or 2^30 (lengths, counts)
  kTruncate,     // a strict prefix
  kBitFlip,      // 1 to 16 random bits flipped
  kNonFinite,    // an 8-byte window set to a NaN, +-inf or +-1e308, or a 4-byte one to a
                 // float NaN or inf (every double or float field, where aligned)
  kFingerprint,  // the type's 8-byte fingerprint replaced
  kRandom,       // random bytes of a random length, up to twice the message
  kTrailing,     // the whole message with random bytes after it
};
inline constexpr int kNumMutations = 7;

/// The mutation's name as the fuzzer prints it ("boundary", ...).
const char* MutationName(Mutation m);

/// The boundary values written by kBoundary.
inline constexpr int32_t kBoundaryValues[] = {INT32_MIN, -1, 0, INT32_MAX, 1 << 30};

/// Every kBoundary variant of `valid` (each window, each value) and every kTruncate one, in
/// a fixed order: the deterministic sweep.
std::vector<std::vector<uint8_t>> BoundarySweep(const std::vector<uint8_t>& valid);

/// Draws mutations of `valid` at random (seeded), each kind equally often.
class Mutator {
 public:
  Mutator(std::vector<uint8_t> valid, uint64_t seed);
  /// The next hostile message; *kind says which mutation made it.
  std::vector<uint8_t> Next(Mutation* kind);

 private:
  std::vector<uint8_t> Mutate(Mutation kind);
  std::vector<uint8_t> valid_;
  std::mt19937_64 rng_;
};

}  // namespace hexapod::fuzz
