// The shell of `hexapod-log record`: starts lcm-logger, waits for a stop request, stops it
// losslessly (see recorder.h). Reads clocks, spawns processes, opens LCM.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>

#include "bus/channels.h"
#include "bus/lcm_shell.h"
#include "logger/recorder.h"

extern char** environ;

namespace hexapod::logger {
namespace {

void SleepMs(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

std::string DescribeStatus(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "stopped";
}

// Waits up to `timeout_ms` for `pid`; true and *status when it ended.
bool WaitFor(pid_t pid, int timeout_ms, int* status) {
  for (int waited = 0;; waited += 10) {
    const pid_t r = ::waitpid(pid, status, WNOHANG);
    if (r == pid) return true;
    if (r < 0 || waited >= timeout_ms) return false;
    SleepMs(10);
  }
}

// The native writer: our own subscription (large queue) and lcm::LogFile.
class NativeWriter {
 public:
  NativeWriter(const RecordOptions& options, std::string base)
      : options_(options), base_(std::move(base)) {}

  bool Open() {
    std::string path;
    if (options_.rotate > 0) {
      // As lcm-logger --rotate: FILE.0 is the newest; the oldest beyond N is removed.
      std::error_code ec;
      std::filesystem::remove(SplitFileName(options_, base_, options_.rotate - 1), ec);
      for (int i = options_.rotate - 2; i >= 0; --i) {
        std::filesystem::rename(SplitFileName(options_, base_, i),
                                SplitFileName(options_, base_, i + 1), ec);
      }
      path = SplitFileName(options_, base_, 0);
    } else {
      // As lcm-logger -i: the first free index.
      while (std::filesystem::exists(SplitFileName(options_, base_, index_)) &&
             options_.split_mb > 0) {
        ++index_;
      }
      path = SplitFileName(options_, base_, index_++);
    }
    file_ = std::make_unique<lcm::LogFile>(path, "w");
    if (!file_->good()) {
      std::fprintf(stderr, "hexapod-log record: cannot write '%s'\n", path.c_str());
      return false;
    }
    bytes_ = 0;
    files_.push_back(path);
    return true;
  }

  void On(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    if (!file_) return;
    lcm::LogEvent ev{};
    ev.timestamp = rbuf->recv_utime;
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(rbuf->data_size);
    ev.data = rbuf->data;
    if (file_->writeEvent(&ev) != 0) {
      ++write_errors_;
      return;
    }
    ++events_;
    bytes_ += 28 + static_cast<int64_t>(channel.size()) + rbuf->data_size;
    if (channel == channels::kLoggerMark &&
        std::string(static_cast<const char*>(rbuf->data), rbuf->data_size) == token_) {
      token_seen_ = true;
    }
    if (options_.split_mb > 0 && static_cast<double>(bytes_) > options_.split_mb * 1e6) {
      std::fflush(file_->getFilePtr());
      file_.reset();
      Open();
    }
  }

  void Flush() {
    if (file_) std::fflush(file_->getFilePtr());
  }
  void Close() { file_.reset(); }
  void Expect(const std::string& token) {
    token_ = token;
    token_seen_ = false;
  }
  bool token_seen() const { return token_seen_; }
  int64_t events() const { return events_; }
  int64_t write_errors() const { return write_errors_; }
  const std::vector<std::string>& files() const { return files_; }

 private:
  const RecordOptions& options_;
  std::string base_;
  std::unique_ptr<lcm::LogFile> file_;
  int index_ = 0;
  int64_t bytes_ = 0, events_ = 0, write_errors_ = 0;
  std::string token_;
  bool token_seen_ = false;
  std::vector<std::string> files_;
};

int RunNativeRecorder(const RecordOptions& options, const std::string& path) {
  const char* env_url = std::getenv("LCM_DEFAULT_URL");
  const std::string url = NativeWriterUrl(options.lcm_url, env_url ? env_url : "");
  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(url));
  NativeWriter writer(options, path);
  if (!writer.Open()) return 1;
  const std::string pattern = options.channels.empty() ? channels::kAllPattern : options.channels;
  lcm::Subscription* sub = lcm->subscribe("(?:" + pattern + "|" + channels::kLoggerMark + ")",
                                          &NativeWriter::On, &writer);
  sub->setQueueCapacity(kNativeQueueCapacity);
  bus::InstallStopHandlers();
  if (!options.quiet) {
    std::fprintf(stderr, "hexapod-log record: native writer on '%s', channels %s, file %s\n",
                 url.c_str(), pattern.c_str(), writer.files().back().c_str());
  }
  const int64_t start_us = bus::MonotonicMicros();
  int64_t last_flush_us = start_us;
  auto pump = [&] {
    bus::HandleFor(*lcm, 10);
    const int64_t now = bus::MonotonicMicros();
    if (now - last_flush_us >= int64_t{options.flush_interval_ms} * 1000) {
      writer.Flush();
      last_flush_us = now;
    }
  };
  while (!bus::StopRequested()) {
    if (options.duration_s > 0 &&
        bus::MonotonicMicros() - start_us >= static_cast<int64_t>(options.duration_s * 1e6)) {
      break;
    }
    pump();
  }
  // Same two rounds as with lcm-logger, but the marker comes back to our own handler.
  const int64_t stop_us = bus::MonotonicMicros();
  const int64_t deadline_us = stop_us + static_cast<int64_t>(options.stop_timeout_s * 1e6);
  const std::string token_base = "hexapod-log stop " + std::to_string(::getpid()) + " " +
                                 std::to_string(bus::WallTimeMicros()) + " round ";
  bool caught_up = false;
  for (int round = 1; round <= 2; ++round) {
    const std::string token = token_base + std::to_string(round);
    writer.Expect(token);
    int64_t last_publish_us = -1;
    while (!writer.token_seen() && bus::MonotonicMicros() < deadline_us) {
      const int64_t now_us = bus::MonotonicMicros();
      if (last_publish_us < 0 || now_us - last_publish_us >= 250000) {
        lcm->publish(channels::kLoggerMark, token.data(), static_cast<unsigned>(token.size()));
        last_publish_us = now_us;
      }
      pump();
    }
    if (!writer.token_seen()) break;
    caught_up = round == 2;
  }
  writer.Close();
  const double wait_ms = static_cast<double>(bus::MonotonicMicros() - stop_us) * 1e-3;
  if (writer.write_errors() > 0) {
    std::fprintf(stderr, "hexapod-log record: %lld events could not be written (disk full?)\n",
                 static_cast<long long>(writer.write_errors()));
    return 1;
  }
  if (!caught_up) {
    std::fprintf(stderr,
                 "hexapod-log record: our own stop marker did not come back within %.1f s "
                 "(multicast not looped back?): messages published before the stop may be "
                 "missing\n",
                 options.stop_timeout_s);
    return 1;
  }
  if (!options.quiet) {
    std::error_code ec;
    for (const std::string& file : writer.files()) {
      std::fprintf(stderr, "hexapod-log record: wrote %s (%jd bytes)\n", file.c_str(),
                   static_cast<intmax_t>(std::filesystem::file_size(file, ec)));
    }
    std::fprintf(stderr,
                 "hexapod-log record: %lld events, stopped losslessly (caught up in %.0f ms)\n",
                 static_cast<long long>(writer.events()), wait_ms);
  }
  return 0;
}

}  // namespace

int RunRecorder(const RecordOptions& options) {
  namespace fs = std::filesystem;
  // Before any file exists: a bad pattern must not leave an empty log behind.
  if (!options.channels.empty() && !bus::IsValidChannelPattern(options.channels)) {
    std::fprintf(stderr, "hexapod-log record: --channels '%s' is not a valid regular expression\n",
                 options.channels.c_str());
    return 2;
  }
  std::error_code ec;
  fs::create_directories(options.dir, ec);
  if (ec) {
    std::fprintf(stderr, "hexapod-log record: cannot create directory '%s': %s\n",
                 options.dir.c_str(), ec.message().c_str());
    return 1;
  }
  std::string base = LogBaseName(options, std::time(nullptr));
  fs::path path = fs::path(options.dir) / base;
  // lcm-logger refuses an existing file (we never pass -f); -i and --rotate pick their own.
  if (options.rotate == 0 && options.split_mb == 0) {
    const std::string stem = path.stem().string();
    for (int n = 2; fs::exists(path); ++n) {
      path = fs::path(options.dir) / (stem + "-" + std::to_string(n) + path.extension().string());
    }
  }
  if (options.writer == "native") {
    // Validates the options the same way (sizes, rotation) before recording.
    (void)LoggerCommand(options, path.string());
    return RunNativeRecorder(options, path.string());
  }
  const std::vector<std::string> command = LoggerCommand(options, path.string());

  // Our own LCM, to publish the stop marker (opened first: a bad URL fails before logging).
  std::unique_ptr<lcm::LCM> lcm(bus::OpenLcm(options.lcm_url));
  bus::InstallStopHandlers();

  std::vector<char*> argv;
  for (const std::string& arg : command) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Its own process group: a terminal's Ctrl-C must reach us, not lcm-logger.
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t default_signals;
  sigemptyset(&default_signals);
  sigaddset(&default_signals, SIGINT);
  sigaddset(&default_signals, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &default_signals);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int spawn_error = posix_spawnp(&pid, argv[0], nullptr, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  if (spawn_error != 0) {
    std::fprintf(stderr, "hexapod-log record: cannot start '%s': %s\n", argv[0],
                 std::strerror(spawn_error));
    return 1;
  }
  if (!options.quiet) {
    std::string line;
    for (const std::string& arg : command) line += (line.empty() ? "" : " ") + arg;
    std::fprintf(stderr, "hexapod-log record: %s (pid %d)\n", line.c_str(), static_cast<int>(pid));
  }

  const int64_t start_us = bus::MonotonicMicros();
  int status = 0;
  while (!bus::StopRequested()) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      std::fprintf(stderr, "hexapod-log record: lcm-logger %s before a stop was requested\n",
                   DescribeStatus(status).c_str());
      return 1;
    }
    if (options.duration_s > 0 &&
        bus::MonotonicMicros() - start_us >= static_cast<int64_t>(options.duration_s * 1e6)) {
      break;
    }
    SleepMs(20);
  }

  // Two rounds: the first marker proves everything received before it is on disk; the
  // second, sent once the first is seen, covers a message from another sender that was
  // published just before the stop request but overtaken by the first marker on its way
  // through the kernel (another CPU's backlog).
  const int64_t stop_us = bus::MonotonicMicros();
  const int64_t deadline_us = stop_us + static_cast<int64_t>(options.stop_timeout_s * 1e6);
  const std::string token_base = "hexapod-log stop " + std::to_string(::getpid()) + " " +
                                 std::to_string(bus::WallTimeMicros()) + " round ";
  MarkerWatcher watcher(token_base + "1");
  watcher.SkipExisting(LogFilesFor(path.string()));
  bool caught_up = false;
  for (int round = 1; round <= 2 && !caught_up;) {
    const std::string token = token_base + std::to_string(round);
    watcher.set_token(token);
    int64_t last_publish_us = -1;
    bool seen = false;
    while (bus::MonotonicMicros() < deadline_us) {
      const int64_t now_us = bus::MonotonicMicros();
      // Republished now and then: a UDP datagram can be lost.
      if (last_publish_us < 0 || now_us - last_publish_us >= 250000) {
        lcm->publish(channels::kLoggerMark, token.data(), static_cast<unsigned>(token.size()));
        last_publish_us = now_us;
      }
      if (watcher.Seen(LogFilesFor(path.string()))) {
        seen = true;
        break;
      }
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        std::fprintf(stderr, "hexapod-log record: lcm-logger %s while stopping\n",
                     DescribeStatus(status).c_str());
        return 1;
      }
      SleepMs(5);
    }
    if (!seen) break;
    if (round == 2) caught_up = true;
    ++round;
  }
  const double wait_ms = static_cast<double>(bus::MonotonicMicros() - stop_us) * 1e-3;

  ::kill(pid, SIGINT);
  if (!WaitFor(pid, 5000, &status)) {
    std::fprintf(stderr, "hexapod-log record: lcm-logger ignored SIGINT for 5 s, killing it\n");
    ::kill(pid, SIGKILL);
    WaitFor(pid, 5000, &status);
  }
  if (!caught_up) {
    std::fprintf(stderr,
                 "hexapod-log record: the log did not catch up within %.1f s (stop marker not "
                 "written): messages published before the stop may be missing\n",
                 options.stop_timeout_s);
    return 1;
  }
  if (!options.quiet) {
    for (const std::string& file : LogFilesFor(path.string())) {
      std::fprintf(stderr, "hexapod-log record: wrote %s (%jd bytes)\n", file.c_str(),
                   static_cast<intmax_t>(fs::file_size(file, ec)));
    }
    std::fprintf(stderr, "hexapod-log record: stopped losslessly (log caught up in %.0f ms)\n",
                 wait_ms);
  }
  return 0;
}

}  // namespace hexapod::logger
