#pragma once

// Numbers in messages to users: the shortest text that reads back as the same double
// ("0.5", "50", "1e-06"), never std::to_string's "0.500000". Pure.

#include <charconv>
#include <string>

namespace hexapod {

inline std::string NumberText(double value) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

}  // namespace hexapod
