// POSIX termios backend: pseudo-terminals (the simulator, socat pairs) and any tty that
// libserialport will not open. Raw 8N1, flow control through the line discipline.
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fd_port.hpp"
#include "port_backends.hpp"

namespace burin::plotter::detail {

namespace {

speed_t speed_constant(int baud) {
  switch (baud) {
    case 1200:
      return B1200;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    default:
      return B0;
  }
}

class TermiosPort final : public FdPort {
 public:
  TermiosPort(std::string path, int fd) : FdPort(PortBackend::termios, std::move(path), fd) {}
  ~TermiosPort() override { close(); }
  void close() override {
    if (fd_ >= 0) release_exclusive();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
};

}  // namespace

OpenResult open_termios(const std::string& resolved, const PortSettings& settings) {
  OpenResult result;
  const speed_t speed = speed_constant(settings.baud);
  if (speed == B0) {
    result.status = PortStatus::bad_config;
    result.message = resolved + ": unsupported baud rate " + std::to_string(settings.baud);
    return result;
  }
  const int fd = ::open(resolved.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    result.status = status_from_open_errno(errno);
    result.message = resolved + ": cannot open: " + std::strerror(errno);
    return result;
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    result.status = errno == ENOTTY ? PortStatus::not_a_tty : PortStatus::io_error;
    result.message = resolved + ": a character device but not a terminal, so not a serial port (" +
                     std::strerror(errno) + ")";
    ::close(fd);
    return result;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  if (settings.flow == machine::Flow::xon_xoff)
    tio.c_iflag |= IXON;  // device's XOFF stops our output
  if (settings.flow == machine::Flow::rts_cts) tio.c_cflag |= CRTSCTS;
  // Whoever made the pty may have left the control characters zeroed (openpty with a blank
  // termios): XON/XOFF only works if START/STOP are really DC1/DC3.
  tio.c_cc[VSTART] = 0x11;
  tio.c_cc[VSTOP] = 0x13;
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    result.status = PortStatus::bad_config;
    result.message = resolved + ": cannot configure (tcsetattr: " + std::strerror(errno) + ")";
    ::close(fd);
    return result;
  }
  result.port = std::make_unique<TermiosPort>(resolved, fd);
  return result;
}

}  // namespace burin::plotter::detail
