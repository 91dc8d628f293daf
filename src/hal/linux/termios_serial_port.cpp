#include "stride/hal/linux/termios_serial_port.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

namespace stride::hal {
namespace {

bool speed_for(std::uint32_t baud, speed_t& speed) {
  switch (baud) {
    case 1200: speed = B1200; return true;
    case 2400: speed = B2400; return true;
    case 4800: speed = B4800; return true;
    case 9600: speed = B9600; return true;
    case 19200: speed = B19200; return true;
    case 38400: speed = B38400; return true;
    case 57600: speed = B57600; return true;
    case 115200: speed = B115200; return true;
    case 230400: speed = B230400; return true;
    case 460800: speed = B460800; return true;
    case 500000: speed = B500000; return true;
    case 1000000: speed = B1000000; return true;
    default: return false;
  }
}

std::uint64_t now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000u +
         static_cast<std::uint64_t>(ts.tv_nsec) / 1000000u;
}

int remaining_ms(std::uint64_t deadline_ms) {
  const std::uint64_t now = now_ms();
  return now >= deadline_ms ? 0 : static_cast<int>(deadline_ms - now);
}

}  // namespace

bool termios_supports_baud(std::uint32_t baud) {
  speed_t speed{};
  return speed_for(baud, speed);
}

Status TermiosSerialPort::open(const char* path, std::uint32_t baud) {
  close();
  speed_t speed{};
  if (!speed_for(baud, speed)) {
    return report_error(Status::kNotSupported, "TermiosSerialPort::open: baud rate");
  }
  const int fd = ::open(path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    last_errno_ = errno;
    return report_error(Status::kIoError, "TermiosSerialPort::open: open");
  }
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    last_errno_ = errno;
    ::close(fd);
    return report_error(Status::kIoError, "TermiosSerialPort::open: not a tty");
  }
  cfmakeraw(&tio);
  tio.c_cflag &= static_cast<tcflag_t>(~(CSTOPB | PARENB | CRTSCTS | CSIZE));
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= static_cast<tcflag_t>(~(IXON | IXOFF | IXANY));
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (cfsetispeed(&tio, speed) != 0 || cfsetospeed(&tio, speed) != 0 ||
      tcsetattr(fd, TCSANOW, &tio) != 0) {
    last_errno_ = errno;
    ::close(fd);
    return report_error(Status::kIoError, "TermiosSerialPort::open: tcsetattr");
  }
  tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  last_errno_ = 0;
  return Status::kOk;
}

void TermiosSerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Status TermiosSerialPort::write(const std::uint8_t* data, std::size_t size,
                                std::uint32_t timeout_ms) {
  if (fd_ < 0) return report_error(Status::kIoError, "TermiosSerialPort::write: not open");
  const std::uint64_t deadline = now_ms() + timeout_ms;
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      last_errno_ = errno;
      return Status::kIoError;
    }
    const int wait = remaining_ms(deadline);
    if (wait == 0) return Status::kTimeout;
    pollfd pfd{fd_, POLLOUT, 0};
    const int ready = ::poll(&pfd, 1, wait);
    if (ready < 0 && errno != EINTR) {
      last_errno_ = errno;
      return Status::kIoError;
    }
    if (ready > 0 && (pfd.revents & (POLLERR | POLLNVAL)) != 0) {
      last_errno_ = EIO;
      return Status::kIoError;
    }
  }
  return Status::kOk;
}

Status TermiosSerialPort::read(std::uint8_t* data, std::size_t capacity, std::size_t& received,
                               std::uint32_t timeout_ms) {
  received = 0;
  if (fd_ < 0) return report_error(Status::kIoError, "TermiosSerialPort::read: not open");
  const std::uint64_t deadline = now_ms() + timeout_ms;
  for (;;) {
    const ssize_t n = ::read(fd_, data, capacity);
    if (n > 0) {
      received = static_cast<std::size_t>(n);
      return Status::kOk;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      last_errno_ = errno;  // EIO: the other end of a pty hung up
      return Status::kIoError;
    }
    const int wait = remaining_ms(deadline);
    if (wait == 0) return Status::kTimeout;
    pollfd pfd{fd_, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, wait);
    if (ready < 0 && errno != EINTR) {
      last_errno_ = errno;
      return Status::kIoError;
    }
    if (ready == 0) return Status::kTimeout;
    if ((pfd.revents & POLLIN) == 0 && (pfd.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0) {
      last_errno_ = EIO;
      return Status::kIoError;
    }
  }
}

std::size_t TermiosSerialPort::discard_input() {
  if (fd_ < 0) return 0;
  std::size_t dropped = 0;
  std::uint8_t scratch[64];
  for (;;) {
    const ssize_t n = ::read(fd_, scratch, sizeof scratch);
    if (n <= 0) break;
    dropped += static_cast<std::size_t>(n);
  }
  return dropped;
}

}  // namespace stride::hal
