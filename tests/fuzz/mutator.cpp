#include "tests/fuzz/mutator.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace hexapod::fuzz {
namespace {

void PutBigEndian(std::vector<uint8_t>* buf, size_t at, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) (*buf)[at + i] = static_cast<uint8_t>(v >> (8 * (bytes - 1 - i)));
}

uint64_t BitsOf(double v) {
  uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

uint32_t BitsOf(float v) {
  uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

}  // namespace

const char* MutationName(Mutation m) {
  switch (m) {
    case Mutation::kBoundary:
      return "boundary";
    case Mutation::kTruncate:
      return "truncate";
    case Mutation::kBitFlip:
      return "bit_flip";
    case Mutation::kNonFinite:
      return "non_finite";
    case Mutation::kFingerprint:
      return "fingerprint";
    case Mutation::kRandom:
      return "random";
    case Mutation::kTrailing:
      return "trailing";
  }
  return "?";
}

std::vector<std::vector<uint8_t>> BoundarySweep(const std::vector<uint8_t>& valid) {
  std::vector<std::vector<uint8_t>> out;
  for (size_t at = 0; at + 4 <= valid.size(); ++at) {
    for (int32_t v : kBoundaryValues) {
      std::vector<uint8_t> m = valid;
      PutBigEndian(&m, at, static_cast<uint32_t>(v), 4);
      out.push_back(std::move(m));
    }
  }
  for (size_t size = 0; size < valid.size(); ++size) {
    out.emplace_back(valid.begin(), valid.begin() + static_cast<std::ptrdiff_t>(size));
  }
  return out;
}

Mutator::Mutator(std::vector<uint8_t> valid, uint64_t seed)
    : valid_(std::move(valid)), rng_(seed) {}

std::vector<uint8_t> Mutator::Next(Mutation* kind) {
  *kind = static_cast<Mutation>(std::uniform_int_distribution<int>(0, kNumMutations - 1)(rng_));
  return Mutate(*kind);
}

std::vector<uint8_t> Mutator::Mutate(Mutation kind) {
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng_); };
  auto byte = [&] {
    return static_cast<uint8_t>(std::uniform_int_distribution<int>(0, 255)(rng_));
  };
  std::vector<uint8_t> m = valid_;
  const size_t n = m.size();
  switch (kind) {
    case Mutation::kBoundary:
      if (n >= 4) PutBigEndian(&m, pick(n - 3), static_cast<uint32_t>(kBoundaryValues[pick(5)]), 4);
      break;
    case Mutation::kTruncate:
      m.resize(pick(n));
      break;
    case Mutation::kBitFlip: {
      const size_t flips = 1 + pick(16);
      for (size_t i = 0; i < flips; ++i) m[pick(n)] ^= static_cast<uint8_t>(1u << pick(8));
      break;
    }
    case Mutation::kNonFinite: {
      constexpr double kInf = std::numeric_limits<double>::infinity();
      const double doubles[] = {std::numeric_limits<double>::quiet_NaN(), kInf, -kInf, 1e308,
                                -1e308};
      if (pick(2) == 0 && n >= 8) {
        PutBigEndian(&m, pick(n - 7), BitsOf(doubles[pick(5)]), 8);
      } else if (n >= 4) {
        const float floats[] = {std::numeric_limits<float>::quiet_NaN(),
                                std::numeric_limits<float>::infinity()};
        PutBigEndian(&m, pick(n - 3), BitsOf(floats[pick(2)]), 4);
      }
      break;
    }
    case Mutation::kFingerprint:
      for (size_t i = 0; i < 8 && i < n; ++i) m[i] = byte();
      break;
    case Mutation::kRandom:
      m.resize(pick(2 * n + 1));
      for (uint8_t& b : m) b = byte();
      break;
    case Mutation::kTrailing: {
      const size_t extra = 1 + pick(64);
      for (size_t i = 0; i < extra; ++i) m.push_back(byte());
      break;
    }
  }
  return m;
}

}  // namespace hexapod::fuzz
