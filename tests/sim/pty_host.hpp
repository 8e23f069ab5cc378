// The host side of a test: opens the emulator's slave pty like a serial port and talks to it
// with timeouts (nothing in a test may hang).
#pragma once
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>

namespace burin::sim::test {

class PtyHost {
 public:
  explicit PtyHost(const std::string& path, bool kernel_xon_xoff = false,
                   bool kernel_rts_cts = false) {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path);
    termios t{};
    tcgetattr(fd_, &t);
    cfmakeraw(&t);
    if (kernel_xon_xoff) t.c_iflag |= IXON;    // the tty driver stops our output on XOFF
    if (kernel_rts_cts) t.c_cflag |= CRTSCTS;  // ... or while CTS is low (the emulator's model)
    tcsetattr(fd_, TCSANOW, &t);
  }
  ~PtyHost() {
    if (fd_ >= 0) ::close(fd_);
  }
  PtyHost(const PtyHost&) = delete;
  PtyHost& operator=(const PtyHost&) = delete;
  int fd() const { return fd_; }

  void write_all(const std::string& s) {
    std::size_t done = 0;
    while (done < s.size()) {
      const ssize_t n = ::write(fd_, s.data() + done, s.size() - done);
      if (n <= 0) throw std::runtime_error("write to pty failed");
      done += static_cast<std::size_t>(n);
    }
  }
  // Reads whatever arrives within `ms` (returns early once `until` appears, if given).
  std::string read_for(int ms, const std::string& until = "") {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    for (bool first = true; first || std::chrono::steady_clock::now() < deadline; first = false) {
      if (!until.empty() && buffer_.find(until) != std::string::npos) break;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, ms > 0 ? 5 : 0) <= 0) continue;
      if (p.revents & (POLLHUP | POLLERR)) {
        hung_up_ = true;
        break;
      }
      char b[512];
      const ssize_t n = ::read(fd_, b, sizeof b);
      if (n <= 0) {
        hung_up_ = true;
        break;
      }
      buffer_.append(b, static_cast<std::size_t>(n));
    }
    std::string out = std::move(buffer_);
    buffer_.clear();
    return out;
  }
  // Reads up to and including the next "\r\n"-terminated line (without terminator).
  std::string read_line(int ms) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    for (;;) {
      const std::size_t eol = buffer_.find("\r\n");
      if (eol != std::string::npos) {
        std::string line = buffer_.substr(0, eol);
        buffer_.erase(0, eol + 2);
        if (!line.empty()) return line;
        continue;
      }
      if (std::chrono::steady_clock::now() >= deadline) return "<timeout>";
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 5) <= 0) continue;
      char b[512];
      const ssize_t n = ::read(fd_, b, sizeof b);
      if (n <= 0) {
        hung_up_ = true;
        return "<hangup>";
      }
      buffer_.append(b, static_cast<std::size_t>(n));
    }
  }
  bool hung_up() const { return hung_up_; }

 private:
  int fd_ = -1;
  std::string buffer_;
  bool hung_up_ = false;
};

}  // namespace burin::sim::test
