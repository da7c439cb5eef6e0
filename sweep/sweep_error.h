#pragma once

// The error every part of hexapod-sweep throws for a bad input (a flag, an axis, a file, a
// sweep directory): the message names the flag, key or file and the offending value.

#include <stdexcept>

namespace hexapod::sweep {

class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hexapod::sweep
