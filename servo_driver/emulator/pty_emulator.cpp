#include "servo_driver/emulator/pty_emulator.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace hexapod::servo::emu {

int64_t MonotonicUs() {
  using namespace std::chrono;
  return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
}

PtyEmulator::PtyEmulator(EmulatedServos bus, std::string link_path, std::string control_path,
                         std::string state_path)
    : bus_(std::move(bus)),
      link_path_(std::move(link_path)),
      control_path_(std::move(control_path)),
      state_path_(std::move(state_path)) {}

PtyEmulator::~PtyEmulator() {
  Unplug();
  if (control_ >= 0) {
    ::close(control_);
    ::unlink(control_path_.c_str());
  }
}

bool PtyEmulator::Plug(std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = what + ": " + std::strerror(errno);
    Unplug();
    return false;
  };
  master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master_ < 0) return fail("posix_openpt");
  if (grantpt(master_) != 0 || unlockpt(master_) != 0) return fail("grantpt/unlockpt");
  const char* name = ptsname(master_);
  if (!name) return fail("ptsname");
  slave_path_ = name;
  slave_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (slave_ < 0) return fail("open " + slave_path_);
  // Raw from the start: no echo, no line discipline, whoever opens it later.
  termios t{};
  if (tcgetattr(slave_, &t) == 0) {
    cfmakeraw(&t);
    tcsetattr(slave_, TCSANOW, &t);
  }
  if (!link_path_.empty()) {
    const std::string tmp = link_path_ + ".new";
    ::unlink(tmp.c_str());
    if (::symlink(slave_path_.c_str(), tmp.c_str()) != 0) return fail("symlink " + tmp);
    if (::rename(tmp.c_str(), link_path_.c_str()) != 0) return fail("rename to " + link_path_);
  }
  bus_.ResetLine();
  return true;
}

void PtyEmulator::Unplug() {
  if (!link_path_.empty() && master_ >= 0) ::unlink(link_path_.c_str());
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
  slave_ = master_ = -1;
  slave_path_.clear();
}

bool PtyEmulator::Start(std::string* error) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!control_path_.empty()) {
    ::unlink(control_path_.c_str());
    if (::mkfifo(control_path_.c_str(), 0600) != 0) {
      if (error) *error = "mkfifo " + control_path_ + ": " + std::strerror(errno);
      return false;
    }
    // Read-write so that the FIFO always has a writer: no end-of-file between commands.
    control_ = ::open(control_path_.c_str(), O_RDWR | O_NONBLOCK);
    if (control_ < 0) {
      if (error) *error = "open " + control_path_ + ": " + std::strerror(errno);
      return false;
    }
  }
  return Plug(error);
}

std::string PtyEmulator::slave_path() const {
  std::lock_guard<std::mutex> lock(mu_);
  return slave_path_;
}

std::string PtyEmulator::DumpJson() const {
  std::lock_guard<std::mutex> lock(mu_);
  return bus_.DumpJson();
}

std::string PtyEmulator::Execute(const std::string& line) {
  std::lock_guard<std::mutex> lock(mu_);
  std::istringstream in(line);
  std::string cmd;
  if (!(in >> cmd)) return "ok";
  auto servo_arg = [&](EmulatedServo** servo, Faults** faults) -> bool {
    int id = -1;
    if (!(in >> id) || id < 0 || id > 252 || !bus_.Servo(static_cast<uint8_t>(id))) return false;
    *servo = bus_.Servo(static_cast<uint8_t>(id));
    *faults = bus_.FaultsOf(static_cast<uint8_t>(id));
    return true;
  };
  EmulatedServo* servo = nullptr;
  Faults* faults = nullptr;
  if (cmd == "silent" || cmd == "answer") {
    if (!servo_arg(&servo, &faults)) return "error: " + cmd + " needs a servo id";
    faults->silent = cmd == "silent";
    return "ok";
  }
  if (cmd == "mute" || cmd == "unmute") {
    int leg = 0;
    if (!(in >> leg) || leg < 1 || leg > 6) return "error: " + cmd + " needs a leg 1..6";
    for (int id = 3 * leg - 2; id <= 3 * leg; ++id) {
      Faults* f = bus_.FaultsOf(static_cast<uint8_t>(id));
      if (!f) return "error: leg " + std::to_string(leg) + " has no servo " + std::to_string(id);
      f->silent = cmd == "mute";
    }
    return "ok";
  }
  if (cmd == "bad-crc" || cmd == "short") {
    if (!servo_arg(&servo, &faults)) return "error: " + cmd + " needs a servo id";
    int n = 1;
    in >> n;
    (cmd == "bad-crc" ? faults->bad_crc : faults->short_replies) = n;
    return "ok";
  }
  if (cmd == "hw-error") {
    if (!servo_arg(&servo, &faults)) return "error: hw-error needs a servo id";
    std::string bits;
    if (!(in >> bits)) return "error: hw-error needs the bits";
    try {
      servo->InjectHardwareError(static_cast<uint8_t>(std::stoul(bits, nullptr, 0)));
    } catch (const std::exception&) {
      return "error: bad bits '" + bits + "'";
    }
    return "ok";
  }
  if (cmd == "garbage") {
    dxl::Bytes bytes;
    std::string b;
    while (in >> b) {
      try {
        bytes.push_back(static_cast<uint8_t>(std::stoul(b, nullptr, 16)));
      } catch (const std::exception&) {
        return "error: bad byte '" + b + "'";
      }
    }
    bus_.InjectGarbage(bytes);
    return "ok";
  }
  if (cmd == "unplug") {
    Unplug();
    return "ok";
  }
  if (cmd == "replug") {
    if (master_ >= 0) return "ok";
    std::string error;
    return Plug(&error) ? "ok" : "error: " + error;
  }
  if (cmd == "dump") {
    std::string path;
    if (!(in >> path)) return "error: dump needs a path";
    std::ofstream out(path + ".tmp");
    out << bus_.DumpJson() << "\n";
    out.close();
    if (!out || ::rename((path + ".tmp").c_str(), path.c_str()) != 0) {
      return "error: cannot write " + path;
    }
    return "ok";
  }
  return "error: unknown command '" + cmd + "'";
}

void PtyEmulator::WriteState() {
  if (state_path_.empty()) return;
  const std::string tmp = state_path_ + ".tmp";
  {
    std::ofstream out(tmp);
    out << bus_.DumpJson() << "\n";
  }
  ::rename(tmp.c_str(), state_path_.c_str());
}

void PtyEmulator::ServeOnce(int timeout_ms) {
  pollfd fds[2];
  int n = 0;
  int master = -1, control = -1;
  {
    std::lock_guard<std::mutex> lock(mu_);
    master = master_;
    control = control_;
  }
  if (master >= 0) fds[n++] = {master, POLLIN, 0};
  if (control >= 0) fds[n++] = {control, POLLIN, 0};
  if (n == 0) {
    ::usleep(timeout_ms * 1000);
  } else {
    ::poll(fds, n, timeout_ms);
  }
  std::vector<std::string> commands;
  {
    std::lock_guard<std::mutex> lock(mu_);
    const int64_t now = MonotonicUs();
    uint8_t buf[1024];
    if (master_ >= 0 && master_ == master) {
      while (true) {
        const ssize_t got = ::read(master_, buf, sizeof buf);
        if (got <= 0) break;  // EAGAIN: drained (EIO cannot happen: we hold the slave open)
        const dxl::Bytes reply = bus_.Receive(std::span<const uint8_t>(buf, got), now);
        if (!reply.empty()) {
          // A full pty buffer drops the reply, as a bus with nobody listening would.
          const ssize_t w = ::write(master_, reply.data(), reply.size());
          (void)w;
        }
      }
    }
    bus_.Advance(now);
    if (control_ >= 0) {
      while (true) {
        const ssize_t got = ::read(control_, buf, sizeof buf);
        if (got <= 0) break;
        control_buffer_.append(reinterpret_cast<const char*>(buf), got);
      }
      size_t nl;
      while ((nl = control_buffer_.find('\n')) != std::string::npos) {
        commands.push_back(control_buffer_.substr(0, nl));
        control_buffer_.erase(0, nl + 1);
      }
    }
    if (now - last_state_us_ >= 100000) {
      last_state_us_ = now;
      WriteState();
    }
  }
  for (const auto& c : commands) {
    const std::string reply = Execute(c);
    std::fprintf(stderr, "hexapod-servo-emu: '%s' -> %s\n", c.c_str(), reply.c_str());
  }
}

void PtyEmulator::Run(const std::atomic<bool>& stop) {
  while (!stop.load()) ServeOnce(2);
}

}  // namespace hexapod::servo::emu
