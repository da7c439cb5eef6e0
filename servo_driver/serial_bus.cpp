#include "servo_driver/serial_bus.h"

#include <fcntl.h>
#include <libserial/SerialPort.h>
#include <linux/serial.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace hexapod::servo {
namespace {

LibSerial::BaudRate ToLibSerial(int baud) {
  using LibSerial::BaudRate;
  switch (baud) {
    case 9600:
      return BaudRate::BAUD_9600;
    case 57600:
      return BaudRate::BAUD_57600;
    case 115200:
      return BaudRate::BAUD_115200;
    case 1000000:
      return BaudRate::BAUD_1000000;
    case 2000000:
      return BaudRate::BAUD_2000000;
    case 3000000:
      return BaudRate::BAUD_3000000;
    case 4000000:
      return BaudRate::BAUD_4000000;
    default:
      throw std::invalid_argument("unsupported baud rate " + std::to_string(baud));
  }
}

int64_t SteadyMicros() {
  using namespace std::chrono;
  return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int64_t SerialBus::NowUs() const { return SteadyMicros(); }

bool SupportedBaud(int baud) {
  try {
    ToLibSerial(baud);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

SerialBus::SerialBus(std::string path, int baud) : path_(std::move(path)), baud_(baud) {
  ToLibSerial(baud_);  // throws early on a bad rate
}

SerialBus::~SerialBus() { Close(); }

bool SerialBus::IsOpen() const { return port_ && port_->IsOpen(); }

void SerialBus::SetLowLatency(int fd) {
  latency_note_.clear();
  serial_struct ss{};
  if (ioctl(fd, TIOCGSERIAL, &ss) == 0) {
    ss.flags |= ASYNC_LOW_LATENCY;
    latency_note_ = ioctl(fd, TIOCSSERIAL, &ss) == 0
                        ? "ASYNC_LOW_LATENCY set"
                        : std::string("ASYNC_LOW_LATENCY refused: ") + std::strerror(errno);
  } else {
    latency_note_ = std::string("no serial_struct (") + std::strerror(errno) + ")";
  }
  // FTDI adapters (the U2D2 is one) buffer 16 ms by default; 1 ms is what DYNAMIXEL
  // tools set.
  std::error_code ec;
  const auto real = std::filesystem::canonical(path_, ec);
  if (ec) return;
  const auto sysfs =
      std::filesystem::path("/sys/bus/usb-serial/devices") / real.filename() / "latency_timer";
  if (!std::filesystem::exists(sysfs, ec)) return;
  std::ofstream timer(sysfs);
  timer << "1\n";
  timer.flush();
  latency_note_ += timer ? "; latency_timer = 1 ms" : "; latency_timer not writable";
}

bool SerialBus::Open(std::string* error) {
  Close();
  // LibSerial reports a missing or forbidden device as "Bad file descriptor": say what it is.
  if (::access(path_.c_str(), R_OK | W_OK) != 0) {
    const int err = errno;
    last_error_ =
        path_ + ": " +
        (err == ENOENT   ? std::string("no such port (is the USB adapter plugged in?)")
         : err == EACCES ? std::string("permission denied (add the user to the group dialout)")
                         : std::string(std::strerror(err)));
    if (error) *error = last_error_;
    return false;
  }
  auto port = std::make_unique<LibSerial::SerialPort>();
  try {
    port->Open(path_);
    port->SetBaudRate(ToLibSerial(baud_));
    port->SetCharacterSize(LibSerial::CharacterSize::CHAR_SIZE_8);
    port->SetParity(LibSerial::Parity::PARITY_NONE);
    port->SetStopBits(LibSerial::StopBits::STOP_BITS_1);
    port->SetFlowControl(LibSerial::FlowControl::FLOW_CONTROL_NONE);
  } catch (const std::exception& e) {
    last_error_ = path_ + ": " + e.what();
    if (error) *error = last_error_;
    port_ = std::move(port);
    Close();
    return false;
  }
  port_ = std::move(port);
  SetLowLatency(port_->GetFileDescriptor());
  last_error_.clear();
  return true;
}

void SerialBus::Close() {
  if (!port_) return;
  if (port_->IsOpen()) {
    const int fd = port_->GetFileDescriptor();
    ioctl(fd, TIOCNXCL);  // so that the next open (ours or anyone's) is allowed
    try {
      port_->Close();
    } catch (const std::exception&) {
      // LibSerial's Close() first restores the saved termios; on a hung-up tty (unplugged
      // adapter, closed pty master) that fails with EIO and it throws without closing, and
      // its destructor would throw again (terminate). Put a fresh pty master on the same
      // descriptor so the restore succeeds and Close() completes.
      const int spare = posix_openpt(O_RDWR | O_NOCTTY);
      if (spare >= 0) {
        dup2(spare, fd);
        ::close(spare);
        try {
          port_->Close();
        } catch (const std::exception&) {
        }
      }
      if (port_->IsOpen()) {
        // Last resort: close the descriptor ourselves and never run the destructor.
        ::close(fd);
        (void)port_.release();
      }
    }
  }
  port_.reset();
}

IoStatus SerialBus::Lost(const std::string& why) {
  last_error_ = path_ + ": " + why;
  Close();
  return IoStatus::kPortLost;
}

IoStatus SerialBus::Send(std::span<const uint8_t> request) {
  if (!IsOpen()) return Lost("not open");
  try {
    port_->Write(LibSerial::DataBuffer(request.begin(), request.end()));
  } catch (const std::exception& e) {
    return Lost(std::string("write failed: ") + e.what());
  }
  return IoStatus::kOk;
}

IoStatus SerialBus::Drain(int64_t quiet_us, int64_t max_us) {
  if (!IsOpen()) return Lost("not open");
  const int fd = port_->GetFileDescriptor();
  const int64_t end = SteadyMicros() + max_us;
  uint8_t buf[512];
  while (SteadyMicros() < end) {
    pollfd pfd{fd, POLLIN, 0};
    const int64_t wait = std::min(quiet_us, std::max<int64_t>(0, end - SteadyMicros()));
    const timespec ts{static_cast<time_t>(wait / 1000000),
                      static_cast<long>(wait % 1000000) * 1000};
    const int r = ppoll(&pfd, 1, &ts, nullptr);
    if (r == 0) return IoStatus::kOk;  // quiet long enough
    if (r < 0) {
      if (errno == EINTR) continue;
      return Lost(std::string("poll failed: ") + std::strerror(errno));
    }
    if (pfd.revents & POLLIN) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n > 0 || (n < 0 && (errno == EAGAIN || errno == EINTR))) continue;
      return Lost(n == 0 ? "hung up" : std::string("read failed: ") + std::strerror(errno));
    }
    if (pfd.revents & (POLLHUP | POLLERR | POLLNVAL)) return Lost("hung up");
  }
  return IoStatus::kOk;
}

IoStatus SerialBus::Transact(std::span<const uint8_t> request, int64_t timeout_us,
                             const ByteSink& sink) {
  if (!IsOpen()) return Lost("not open");
  const int fd = port_->GetFileDescriptor();
  try {
    port_->FlushInputBuffer();  // a late reply to an earlier request must not be taken
  } catch (const std::exception& e) {
    return Lost(std::string("flush failed: ") + e.what());
  }
  if (const IoStatus s = Send(request); s != IoStatus::kOk) return s;
  const int64_t deadline = SteadyMicros() + timeout_us;
  uint8_t buf[512];
  while (true) {
    const int64_t left = deadline - SteadyMicros();
    if (left <= 0) return IoStatus::kTimeout;
    pollfd pfd{fd, POLLIN, 0};
    const timespec ts{static_cast<time_t>(left / 1000000),
                      static_cast<long>(left % 1000000) * 1000};
    const int r = ppoll(&pfd, 1, &ts, nullptr);
    if (r < 0) {
      if (errno == EINTR) continue;
      return Lost(std::string("poll failed: ") + std::strerror(errno));
    }
    if (r == 0) return IoStatus::kTimeout;
    if (pfd.revents & POLLIN) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n > 0) {
        if (sink(std::span<const uint8_t>(buf, static_cast<size_t>(n)))) return IoStatus::kOk;
        continue;
      }
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      if (n < 0) return Lost(std::string("read failed: ") + std::strerror(errno));
      // n == 0 with POLLIN: end of file, the other side hung up.
      return Lost("hung up");
    }
    if (pfd.revents & (POLLHUP | POLLERR | POLLNVAL)) return Lost("hung up");
  }
}

}  // namespace hexapod::servo
