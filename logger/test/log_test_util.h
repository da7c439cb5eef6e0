#pragma once

// Helpers for the logger tests: write LCM logs (with lcm::LogFile, the format lcm-logger
// writes) and damage them on purpose.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "logger/log_event.h"

namespace hexapod::logger::testing {

struct RawEvent {
  int64_t utime;
  std::string channel;
  std::vector<uint8_t> data;
};

template <class T>
RawEvent Encode(int64_t utime, const std::string& channel, const T& msg) {
  RawEvent ev{utime, channel, std::vector<uint8_t>(msg.getEncodedSize())};
  EXPECT_EQ(msg.encode(ev.data.data(), 0, static_cast<int>(ev.data.size())),
            static_cast<int>(ev.data.size()));
  return ev;
}

inline void WriteLog(const std::string& path, const std::vector<RawEvent>& events) {
  lcm::LogFile log(path, "w");
  ASSERT_TRUE(log.good()) << path;
  for (const RawEvent& e : events) {
    lcm::LogEvent ev{};
    ev.timestamp = e.utime;
    ev.channel = e.channel;
    ev.datalen = static_cast<int32_t>(e.data.size());
    ev.data = const_cast<uint8_t*>(e.data.data());
    ASSERT_EQ(log.writeEvent(&ev), 0);
  }
}

/// Hands `events` to `sink.Add(const Event&)` in order, without a file.
template <class Sink>
void Feed(Sink& sink, const std::vector<RawEvent>& events) {
  for (const RawEvent& e : events) {
    Event ev;
    ev.log_utime = e.utime;
    ev.channel = e.channel;
    ev.data = e.data.data();
    ev.size = static_cast<int32_t>(e.data.size());
    sink.Add(ev);
  }
}

inline std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void WriteBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

/// Bytes of one event in the file: header (28) + channel + data.
inline int64_t EventBytes(const RawEvent& e) {
  return 28 + static_cast<int64_t>(e.channel.size()) + static_cast<int64_t>(e.data.size());
}

/// A fresh directory for one test, removed at the end.
class TempDir {
 public:
  TempDir() {
    std::string tmpl =
        (std::filesystem::temp_directory_path() / "hexapod-log-test-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data()) ? tmpl : std::string();
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string File(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace hexapod::logger::testing
