#include "logger/log_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace hexapod::logger {
namespace {

constexpr uint32_t kSyncWord = 0xEDA1DA01;           // LCM log format: every event starts with it
constexpr int64_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;  // sync, eventnum, timestamp, lengths
constexpr int32_t kMaxChannelBytes = 999;            // LCM's reader rejects longer channel names

uint64_t BigEndian(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

LogReader::LogReader(const std::string& path, int64_t start_offset)
    : path_(path), pos_(start_offset), resume_(start_offset) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open log '" + path + "'");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error("log '" + path + "' is not a regular file");
  }
  size_ = st.st_size;
  if (size_ > 0) {
    void* m = ::mmap(nullptr, static_cast<size_t>(size_), PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
      ::close(fd);
      throw std::runtime_error("cannot read log '" + path + "'");
    }
    map_ = static_cast<const uint8_t*>(m);
    ::madvise(m, static_cast<size_t>(size_), MADV_SEQUENTIAL);
  }
  ::close(fd);  // the mapping stays
}

LogReader::~LogReader() {
  if (map_ != nullptr) ::munmap(const_cast<uint8_t*>(map_), static_cast<size_t>(size_));
}

int64_t LogReader::FindSync(int64_t from) {
  for (int64_t at = std::max<int64_t>(from, 0); at + 4 <= size_; ++at) {
    const void* hit = std::memchr(map_ + at, 0xED, static_cast<size_t>(size_ - 3 - at));
    if (hit == nullptr) return -1;
    at = static_cast<const uint8_t*>(hit) - map_;
    if (BigEndian(map_ + at, 4) == kSyncWord) return at;
  }
  return -1;
}

std::string LogReader::CheckHeader(int64_t at, int64_t* event_bytes) {
  if (at + kHeaderBytes > size_) {
    return "event header cut off after " + std::to_string(size_ - at) + " of " +
           std::to_string(kHeaderBytes) + " bytes";
  }
  const uint8_t* header = map_ + at;
  const auto channel_len = static_cast<int32_t>(BigEndian(header + 20, 4));
  const auto data_len = static_cast<int32_t>(BigEndian(header + 24, 4));
  if (channel_len <= 0 || channel_len > kMaxChannelBytes) {
    return "invalid channel length " + std::to_string(channel_len);
  }
  if (data_len < 0) return "invalid data length " + std::to_string(data_len);
  const int64_t total = kHeaderBytes + int64_t{channel_len} + int64_t{data_len};
  if (at + total > size_) {
    return "event cut off: header says " + std::to_string(total) + " bytes, " +
           std::to_string(size_ - at) + " left in the file";
  }
  for (int32_t i = 0; i < channel_len; ++i) {
    const uint8_t c = header[kHeaderBytes + i];
    if (c < 0x21 || c > 0x7e) return "channel name is not printable ASCII";
  }
  // As LCM's reader does, insist on a sync word (or the end of the file) right after the
  // event: that is what catches a damaged length that still fits in the file.
  if (at + total + 4 <= size_ && BigEndian(map_ + at + total, 4) != kSyncWord) {
    return "event of " + std::to_string(total) +
           " bytes not followed by a sync word (its length is damaged, or garbage follows it)";
  }
  *event_bytes = total;
  return "";
}

void LogReader::AddIssue(int64_t from, int64_t to, const std::string& first_reason) {
  ReadIssue issue;
  issue.offset = from;
  issue.length = to - from;
  const std::string n = std::to_string(to - from) + " byte" + (to - from == 1 ? "" : "s");
  if (to >= size_ && first_reason.find("cut off") != std::string::npos) {
    issue.what = "truncated event at offset " + std::to_string(from) + " (" + first_reason +
                 "): ignored, " + n + " at the end of the file";
  } else if (to >= size_) {
    issue.what = n + " at offset " + std::to_string(from) +
                 " to the end of the file are not an event (" +
                 (first_reason.empty() ? "no sync word" : first_reason) + "): ignored";
  } else {
    issue.what =
        "skipped " + n + " at offset " + std::to_string(from) + " (" +
        (first_reason.empty() ? "garbage, no sync word" : "corrupt event: " + first_reason) +
        "), resynchronised at offset " + std::to_string(to);
  }
  issues_.push_back(issue);
}

const Event* LogReader::Next() {
  const int64_t region_start = pos_;
  std::string first_reason;
  while (pos_ < size_) {
    const int64_t at = FindSync(pos_);
    if (at < 0) break;
    int64_t bytes = 0;
    std::string why = CheckHeader(at, &bytes);
    if (!why.empty()) {
      if (first_reason.empty()) first_reason = why;
      pos_ = at + 1;
      continue;
    }
    if (at > region_start) AddIssue(region_start, at, first_reason);
    const uint8_t* header = map_ + at;
    const auto channel_len = static_cast<int32_t>(BigEndian(header + 20, 4));
    pos_ = at + bytes;
    resume_ = pos_;
    event_.offset = at;
    event_.eventnum = static_cast<int64_t>(BigEndian(header + 4, 8));
    event_.log_utime = static_cast<int64_t>(BigEndian(header + 12, 8));
    event_.channel.assign(reinterpret_cast<const char*>(header + kHeaderBytes),
                          static_cast<size_t>(channel_len));
    event_.data = header + kHeaderBytes + channel_len;
    event_.size = static_cast<int32_t>(bytes - kHeaderBytes - channel_len);
    return &event_;
  }
  if (region_start < size_) AddIssue(region_start, size_, first_reason);
  pos_ = size_;
  return nullptr;
}

std::string FormatIssues(const LogReader& reader) {
  std::string out;
  for (const ReadIssue& issue : reader.issues()) out += reader.path() + ": " + issue.what + "\n";
  return out;
}

}  // namespace hexapod::logger
