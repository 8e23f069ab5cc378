#include "reply_reader.hpp"

#include <cstdio>

namespace burin::plotter::detail {

namespace {
constexpr char kXon = 0x11, kXoff = 0x13;
constexpr std::size_t kMaxLine = 512;  // bytes; a longer "line" is noise, cut it
}  // namespace

PortStatus ReplyReader::pump(int timeout_ms) {
  char buf[1024];
  std::size_t got = 0;
  const PortStatus status = port_.read(buf, sizeof buf, timeout_ms, &got);
  if (got > 0) last_byte_ = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < got; ++i) {
    const char c = buf[i];
    if (c == kXon || c == kXoff) continue;
    if (c == '\n' || c == '\r') {
      if (!partial_.empty()) lines_.push_back(std::move(partial_));
      partial_.clear();
    } else if (partial_.size() < kMaxLine) {
      partial_ += c;
    }
  }
  return status;
}

std::string ReplyReader::pop_line() {
  std::string s = std::move(lines_.front());
  lines_.pop_front();
  return s;
}

PortStatus ReplyReader::next_line(int timeout_ms, std::string* line) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!has_line()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return PortStatus::timeout;
    const PortStatus s = pump(static_cast<int>(left.count()));
    if (s != PortStatus::ok && s != PortStatus::timeout) return s;
  }
  *line = pop_line();
  return PortStatus::ok;
}

std::string printable(const std::string& bytes) {
  std::string out;
  for (const char c : bytes) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    }
  }
  return out;
}

}  // namespace burin::plotter::detail
