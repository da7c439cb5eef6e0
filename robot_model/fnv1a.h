#pragma once

// FNV-1a, 64 bit: the one hash that names a file, a sweep plan or a run's ground truth, stable
// across builds and machines. Pure.

#include <cstdint>
#include <string_view>

namespace hexapod {

inline constexpr uint64_t kFnv1aOffset = 14695981039346656037ull;

/// Hash `h` continued over `bytes` (start from kFnv1aOffset).
inline uint64_t Fnv1a(uint64_t h, std::string_view bytes) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace hexapod
