// HP 7475A interface behaviour (Interfacing and Programming Manual, ch. 10-13), simulated.
#include "hpgl_device.hpp"

#include <algorithm>
#include <cctype>

namespace burin::sim {

namespace {
constexpr int kDefaultBuffer = 1024;  // bytes, HP 7475A
constexpr int kXoffMargin = 128;      // bytes still free when XOFF goes out (host's slack)
}  // namespace

HpglDevice::HpglDevice(const MachineProfile& profile, const Faults& faults, double speed)
    : Device(profile, faults, speed),
      hpgl_(profile_),
      motion_(
          MotionSettings{1u << 20, profile.acceleration, profile.junction_deviation, 40.0, speed}),
      capacity_(profile.rx_buffer > 128 ? profile.rx_buffer : kDefaultBuffer) {
  xoff_level_ = std::min(kXoffMargin, capacity_ / 4);
  xon_level_ = capacity_ / 2;
}

void HpglDevice::reply(const std::string& text, double now) {
  std::string t = text + "\r";
  if (garble_next_) {
    t = garble(t);
    garble_next_ = false;
  }
  send(t, now);
}

void HpglDevice::receive(std::string_view bytes, double now) {
  for (char c : bytes) {
    if (esc_state_ == 0 && c == kEsc) {
      esc_state_ = 1;
      continue;
    }
    if (esc_state_ == 1) {
      esc_state_ = c == '.' ? 2 : 0;
      if (c != '.') io_error_ = static_cast<int>(HpglIoError::invalid_escape);
      continue;
    }
    if (esc_state_ == 2) {
      esc_op_ = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      esc_params_.clear();
      // Instructions with parameters end at ':'; the rest act at once.
      if (std::string_view("@HIMNT").find(esc_op_) != std::string_view::npos) {
        esc_state_ = 3;
      } else {
        esc_state_ = 0;
        device_control(esc_op_, "", now);
      }
      continue;
    }
    if (esc_state_ == 3) {
      if (c == ':') {
        esc_state_ = 0;
        device_control(esc_op_, esc_params_, now);
      } else if (std::isdigit(static_cast<unsigned char>(c)) || c == ';' || c == ' ') {
        if (esc_params_.size() < 64) esc_params_ += c;
      } else {
        esc_state_ = 0;
        io_error_ = static_cast<int>(HpglIoError::invalid_device_byte);
      }
      continue;
    }
    if (c == kXon || c == kXoff || stats_.link_dropped) continue;  // host flow control bytes
    if (lose_byte(now)) continue;
    if (static_cast<int>(buffer_.size()) >= capacity_) {
      ++stats_.bytes_lost;
      io_error_ = static_cast<int>(HpglIoError::buffer_overflow);
      continue;
    }
    buffer_ += c;
    ++stats_.bytes_received;
    stats_.max_rx_bytes = std::max(stats_.max_rx_bytes, static_cast<int>(buffer_.size()));
  }
  flow_control(now);
}

void HpglDevice::device_control(char op, const std::string& /*params*/, double now) {
  switch (op) {
    case 'B':  // buffer space: the true free bytes right now
      reply(std::to_string(rx_free()), now);
      break;
    case 'L':  // buffer size when empty
      reply(std::to_string(capacity_), now);
      break;
    case 'O': {  // extended status: 8 = buffer empty and idle
      const bool empty = buffer_.empty() && motion_.empty();
      reply(std::to_string(empty ? 8 : 0), now);
      break;
    }
    case 'E': {  // extended error: I/O error first, else the HP-GL error; reading clears it
      int code = io_error_;
      if (code == 0) code = hpgl_.error();
      io_error_ = 0;
      hpgl_.clear_error();
      reply(std::to_string(code), now);
      break;
    }
    case 'A':
      reply(profile_.hpgl_device.empty() ? "7475A" : profile_.hpgl_device, now);
      break;
    case 'S':
      reply("0", now);
      break;
    case 'K':  // abort graphics: unexecuted instructions are discarded
      buffer_.clear();
      break;
    case 'R':  // reset handshake
    case 'J':  // abort device control
    case '@':  // plotter configuration (buffer size, handshake): accepted as given
    case 'H':
    case 'I':  // handshake mode 1 parameters
    case 'M':  // output mode
    case 'N':  // handshake mode 2 parameters
    case 'T':
    case 'Y':  // plotter on
    case '(':
    case 'Z':  // plotter off
    case ')':
      break;
    default:
      io_error_ = static_cast<int>(HpglIoError::invalid_escape);
      break;
  }
}

// The handshake the plotter is set to (the profile's flow_control): XON/XOFF bytes on the
// wire, or the hardware line (CTS at the host) dropped and raised. Either way the host's
// driver stops sending; the emulator models that by not reading the pty (emulator.cpp).
void HpglDevice::flow_control(double now) {
  if (profile_.flow_control == machine::Flow::none) return;
  const bool stop = !hold_ && rx_free() < xoff_level_;
  const bool go = hold_ && rx_free() >= xon_level_;
  if (!stop && !go) return;
  hold_ = stop;
  if (profile_.flow_control == machine::Flow::rts_cts) {
    if (stop) ++stats_.cts_dropped;
    return;
  }
  ++(stop ? stats_.xoff_sent : stats_.xon_sent);
  send(std::string(1, stop ? kXoff : kXon), now);
}

void HpglDevice::end_line() {
  stats_.lines_received = line_;
  if (line_ == faults_.garble_at) garble_next_ = true;
  if (line_ == faults_.drop_after) {
    stats_.link_dropped = true;  // the cable is out: nothing after this line arrives
    buffer_.clear();
  }
  if (line_ == faults_.reset_at) {  // power glitch: buffer and motion lost, state as after IN
    buffer_.clear();
    motion_.clear([this](const Block& b) { record(b); });
    hpgl_.initialize();
    ++stats_.resets;
  }
  ++line_;
}

void HpglDevice::advance(double now) {
  constexpr int kMaxInstructions = 4096;  // bounds one call
  for (int k = 0; k < kMaxInstructions; ++k) {
    motion_.advance(now, [this](const Block& b) { record(b); });
    if (!motion_.empty()) break;  // the 7475A has no look-ahead: one instruction at a time
    // Separators before an instruction: their line ends belong to the lines they close.
    while (!buffer_.empty() && !std::isalpha(static_cast<unsigned char>(buffer_[0]))) {
      const bool lf = buffer_[0] == '\n';
      buffer_.erase(0, 1);
      if (lf) end_line();
    }
    std::string instruction;
    std::size_t consumed = 0;
    if (!next_hpgl_instruction(buffer_, false, instruction, consumed)) break;
    const bool ends_line = consumed > 0 && buffer_[consumed - 1] == '\n';
    buffer_.erase(0, consumed);
    std::vector<Block> blocks;
    std::string answer;
    if (line_ == faults_.error_at) {
      io_error_ = faults_.hpgl_error_code;
    } else if (hpgl_.execute(instruction, line_, blocks, &answer) != HpglError::none) {
      ++stats_.errors_sent;
    }
    for (const Block& b : blocks) motion_.push(b);
    if (!answer.empty()) {
      answer.pop_back();  // reply() adds the CR back (and may garble)
      reply(answer, now);
    }
    if (ends_line) end_line();
    flow_control(now);
  }
  flow_control(now);
}

bool HpglDevice::idle() const {
  return buffer_.find_first_not_of(" \r\n;") == std::string::npos && motion_.empty() &&
         !output_pending();
}

}  // namespace burin::sim
