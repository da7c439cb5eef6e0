#pragma once

// Valid messages of every type, for the tests and the fuzzer: every string non-empty and every
// variable-length array non-empty, so that each length and count field is in the encoding.

#include <cstdint>
#include <vector>

#include "bus/message_types.h"

namespace hexapod::test {

/// A valid message of type T (specialised for every type of bus/message_types.h).
template <class T>
T Sample();

/// The encoding of `msg`.
template <class T>
std::vector<uint8_t> Encode(const T& msg) {
  std::vector<uint8_t> buf(msg.getEncodedSize());
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

}  // namespace hexapod::test
