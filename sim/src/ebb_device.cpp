// EiBotBoard command processing and timing, simulated (ebb_device.hpp). Reply texts follow the
// EBB command reference (firmware v3.0+) byte for byte in both syntaxes.
#include "burin/sim/ebb_device.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace burin::sim {
namespace {

constexpr uint64_t kTicksPerServoPeriod = 600;  // 24 ms: 8 channels of 3 ms
constexpr const char* kOk = "OK\r\n";
constexpr const char* kRev = "\n\r";   // the legacy ending of QM, QS, QP, QR, ES data lines
constexpr const char* kNorm = "\r\n";  // the legacy ending of V, QG, QU, QB, QE data lines

uint64_t ticks_of(double seconds) {
  return uint64_t(std::llround(seconds * ebb::kIsrHz));
}

// A command's comma-separated arguments, read as the firmware's extract_number does.
class Args {
 public:
  explicit Args(std::string text) : text_(std::move(text)) {}
  // nullopt with *err set on a malformed or missing (required) value.
  std::optional<long long> next(bool required, long long lo, long long hi, std::string* err) {
    if (pos_ >= text_.size()) {
      if (required) *err = "!4 Err: Missing parameter(s)";
      return std::nullopt;
    }
    if (text_[pos_] != ',') {
      *err = std::string("!5 Err: Need comma next, found: '") + text_[pos_] + "'";
      return std::nullopt;
    }
    ++pos_;
    size_t start = pos_;
    if (pos_ < text_.size() && (text_[pos_] == '-' || text_[pos_] == '+')) ++pos_;
    while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    const std::string field = text_.substr(start, pos_ - start);
    if (field.empty() || field == "-" || field == "+") {
      *err = "!6 Err: Invalid parameter value";
      return std::nullopt;
    }
    errno = 0;
    long long v = std::strtoll(field.c_str(), nullptr, 10);
    if (errno != 0 || v < lo || v > hi) {
      *err = "!6 Err: Invalid parameter value";
      return std::nullopt;
    }
    return v;
  }
  // What follows the last argument read: nothing, or the reference's error for it.
  std::string trailing() const {
    if (pos_ >= text_.size()) return {};
    if (text_[pos_] == ',') return "!7 Err: Extra parameter";
    return std::string("!5 Err: Need comma next, found: '") + text_[pos_] + "'";
  }

 private:
  std::string text_;
  size_t pos_ = 0;
};

std::string name_of(const std::string& command) {
  std::string n = command.substr(0, command.find(','));
  for (char& c : n) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return n;
}

constexpr long long kI32Lo = std::numeric_limits<int32_t>::min();
constexpr long long kI32Hi = std::numeric_limits<int32_t>::max();
constexpr long long kU32Hi = std::numeric_limits<uint32_t>::max();

}  // namespace

EbbDevice::EbbDevice(const MachineProfile& profile, const Faults& faults, double speed,
                     EbbDeviceConfig config)
    : Device(profile, faults, speed), cfg_(std::move(config)) {
  std::sscanf(cfg_.firmware.c_str(), "%d.%d.%d", &version_[0], &version_[1], &version_[2]);
  servo_pos_ = servo_min_;
  servo_target_ = servo_min_;
}

bool EbbDevice::version_at_least(int major, int minor, int patch) const {
  const int v[3] = {major, minor, patch};
  for (int i = 0; i < 3; ++i)
    if (version_[i] != v[i]) return version_[i] > v[i];
  return true;
}

int EbbDevice::rx_free() const {
  return std::max(0, cfg_.rx_capacity - static_cast<int>(rx_.size()));
}

bool EbbDevice::idle() const {
  return rx_.find('\r') == std::string::npos && !blocked_ && fifo_.empty() && !isr_.busy() &&
         !output_pending() && tick_ >= parse_until_;
}

bool EbbDevice::pen_touching() const {
  // The pen meets the paper in the last quarter of the servo's travel towards Servo_Max.
  const double travel = double(servo_max_ - servo_min_);
  if (travel == 0) return false;
  return (servo_pos_ - servo_min_) / travel >= 0.75;
}

void EbbDevice::receive(std::string_view bytes, double now) {
  advance(now);  // what was there before these bytes runs up to their arrival
  for (char c : bytes) {
    if (stats_.link_dropped) return;
    if (lose_byte(now)) continue;
    if (static_cast<int>(rx_.size()) >= cfg_.rx_capacity) {
      ++stats_.bytes_lost;
      continue;
    }
    rx_ += c;
    ++stats_.bytes_received;
    stats_.max_rx_bytes = std::max(stats_.max_rx_bytes, static_cast<int>(rx_.size()));
  }
}

void EbbDevice::reply(const std::string& name, const std::string& data, const char* legacy_end) {
  std::string text;
  if (future_)
    text = data.empty() ? name + "\n" : name + "," + data + "\n";
  else
    text = data + legacy_end;
  send(text, now_s_);
}

void EbbDevice::ok(const std::string& name) {
  if (future_)
    send(name + "\n", now_s_);
  else if (ok_replies_)
    send(kOk, now_s_);
}

void EbbDevice::error(const std::string& name, const std::string& text) {
  ++stats_.errors_sent;
  send(future_ ? name + "," + text + "\n" : text + kOk, now_s_);
}

int EbbDevice::status_byte(bool clear) {
  int s = 0;
  const bool executing = isr_.busy() || isr_has_entry_;
  if (executing && !fifo_.empty()) s |= 1;
  if (isr_.busy() && current_.move.kind != ebb::QueuedMove::Kind::delay) {
    if (current_.move.count[1] != 0 || current_.move.kind == ebb::QueuedMove::Kind::timed) s |= 2;
    if (current_.move.count[0] != 0) s |= 4;
  }
  if (executing) s |= 8;
  if (pen_up_cmd_) s |= 16;
  if (button_latched_) s |= 32;
  if (power_latched_ && power_threshold_ > 0) s |= 64;
  if (clear) button_latched_ = power_latched_ = false;
  return s;
}

void EbbDevice::reset_board(bool reboot) {
  if (reboot) rx_.clear();
  blocked_.reset();
  fifo_.clear();
  isr_ = ebb::Isr{};
  isr_has_entry_ = false;
  fifo_len_ = 1;
  future_ = false;
  ok_replies_ = true;
  limit_checks_ = true;
  checksums_ = false;  // CU settings return to their defaults on a reset or boot
  test_mode_ = false;
  power_threshold_ = 0;
  servo_min_ = 12000, servo_max_ = 16000, rate_up_ = rate_down_ = 0;
  servo_pos_ = servo_target_ = servo_min_;
  pen_up_cmd_ = true;
  button_latched_ = false;
  starving_ = false;
  ++stats_.resets;
}

bool EbbDevice::enqueue(Entry e) {
  if (static_cast<int>(fifo_.size()) >= fifo_len_) return false;
  if (starving_ && e.move.kind != ebb::QueuedMove::Kind::none) {
    // The ISR ran dry after motion and more motion came: a gap in the plot.
    ++stats_.planner_underruns;
    starving_ = false;
  }
  fifo_.push_back(std::move(e));
  stats_.max_planner_blocks = std::max(stats_.max_planner_blocks, static_cast<int>(fifo_.size()));
  if (!isr_.busy()) start_next();
  return true;
}

void EbbDevice::start_next() {
  isr_has_entry_ = false;
  if (fifo_.empty()) return;
  current_ = std::move(fifo_.front());
  fifo_.pop_front();
  if (current_.servo) {
    servo_target_ = current_.servo_target;
    servo_rate_ = current_.servo_rate;
    if (servo_rate_ == 0) servo_pos_ = servo_target_;
  }
  move_from_[0] = isr_.position(0);
  move_from_[1] = isr_.position(1);
  isr_.load(current_.move);
  isr_has_entry_ = isr_.busy();
  if (!isr_.busy()) finish_move();
}

void EbbDevice::finish_move() {
  isr_has_entry_ = false;
  const ebb::QueuedMove::Kind k = current_.move.kind;
  if (k == ebb::QueuedMove::Kind::simple || k == ebb::QueuedMove::Kind::low_level ||
      k == ebb::QueuedMove::Kind::timed) {
    ++stats_.moves_executed;
    const double spm2 = 2 * cfg_.steps_per_mm;
    auto mm = [&](int32_t m1, int32_t m2) { return Vec2{(m1 + m2) / spm2, (m1 - m2) / spm2}; };
    ExecutedMove e;
    e.source_line = current_.line;
    e.pen_down = pen_touching() && !power_lost_;
    e.from = mm(move_from_[0], move_from_[1]);
    e.to = mm(isr_.position(0), isr_.position(1));
    if (e.from.x != e.to.x || e.from.y != e.to.y) executed_.push_back(e);
  }
  current_ = Entry{};
  if (fifo_.empty()) {
    if (k != ebb::QueuedMove::Kind::none) starving_ = true;
  } else {
    start_next();
  }
}

void EbbDevice::servo_step(uint64_t ticks) {
  if (servo_pos_ == servo_target_) return;
  const double delta = double(servo_rate_) * double(ticks) / kTicksPerServoPeriod;
  if (servo_pos_ < servo_target_)
    servo_pos_ = std::min<double>(servo_target_, servo_pos_ + delta);
  else
    servo_pos_ = std::max<double>(servo_target_, servo_pos_ - delta);
}

void EbbDevice::advance(double now) {
  now_s_ = now;
  const uint64_t target =
      speed_ > 0 ? ticks_of(now * speed_) : std::numeric_limits<uint64_t>::max();
  run_until(target);
}

void EbbDevice::run_until(uint64_t target) {
  const uint64_t button_tick = cfg_.button_at >= 0 ? ticks_of(cfg_.button_at) : UINT64_MAX;
  const uint64_t power_tick = cfg_.power_loss_at >= 0 ? ticks_of(cfg_.power_loss_at) : UINT64_MAX;
  for (int guard = 0; guard < 10'000'000; ++guard) {
    if (!button_done_ && tick_ >= button_tick) {
      button_done_ = true;
      button_latched_ = true;
    }
    if (!power_lost_ && tick_ >= power_tick) {
      // V+ drops: the drivers lose power, so the move in progress and the FIFO are lost and
      // the pen falls back up; the board itself stays on USB and latches QG bit 6.
      power_lost_ = true;
      power_latched_ = true;
      isr_.abort();
      fifo_.clear();
      if (blocked_) ok(blocked_name_);  // the parser was holding it: taken, and lost
      blocked_.reset();
      isr_has_entry_ = false;
      servo_pos_ = servo_target_ = servo_min_;
      starving_ = false;
    }
    // The parser: a motion command waiting for room goes in first; else the next command.
    if (tick_ >= parse_until_) {
      if (blocked_) {
        if (enqueue(*blocked_)) {
          blocked_.reset();
          ok(blocked_name_);
          continue;
        }
      } else if (parse_next()) {
        continue;
      }
    }
    if (tick_ >= target) return;
    // Time passes up to the next thing that can change: parser free, a fault, the target.
    uint64_t next = target;
    if (parse_until_ > tick_) next = std::min(next, parse_until_);
    if (!button_done_) next = std::min(next, std::max(button_tick, tick_ + 1));
    if (!power_lost_) next = std::min(next, std::max(power_tick, tick_ + 1));
    const bool parser_waits =
        tick_ >= parse_until_ && !blocked_ && rx_.find('\r') == std::string::npos;
    if (!isr_.busy()) {
      if (next == std::numeric_limits<uint64_t>::max()) return;  // instant mode: all done
      if (parser_waits && speed_ <= 0) return;
      servo_step(next - tick_);
      tick_ = next;
      continue;
    }
    const uint64_t used = isr_.run(next - tick_);
    busy_ticks_ += used;
    servo_step(used);
    tick_ += used;
    if (!isr_.busy()) finish_move();
  }
}

bool EbbDevice::parse_next() {
  if (stats_.link_dropped) return false;
  const size_t cr = rx_.find('\r');
  if (cr == std::string::npos) {
    if (static_cast<int>(rx_.size()) >= cfg_.rx_capacity) {
      // 255 bytes without a CR overflow the firmware's command buffer.
      rx_.clear();
      error("", "!3 Err: RX Buffer overrun");
    }
    return false;
  }
  std::string command = rx_.substr(0, cr);
  rx_.erase(0, cr + 1);
  command.erase(std::remove(command.begin(), command.end(), '\n'), command.end());
  ++line_;
  ++stats_.lines_received;
  if (faults_.drop_after > 0 && line_ > faults_.drop_after) {
    stats_.link_dropped = true;
    return false;
  }
  if (faults_.reset_at > 0 && line_ == faults_.reset_at) {
    reset_board(true);
    return true;
  }
  if (command.empty()) return true;
  execute(command);
  return true;
}

void EbbDevice::execute(const std::string& sent) {
  std::string raw = sent;
  if (checksums_) {
    // CU,54,1: the last field is 0x100 minus the byte sum of everything before its comma.
    const size_t comma = raw.rfind(',');
    const std::string name = name_of(raw);
    if (comma == std::string::npos) return error(name, "!10 Err: No checksum found but required");
    unsigned sum = 0;
    for (size_t i = 0; i < comma; ++i) sum += static_cast<unsigned char>(raw[i]);
    const unsigned expected = (0x100u - (sum & 0xFFu)) & 0xFFu;
    if (raw.substr(comma + 1) != std::to_string(expected))
      return error(name, "!9 Err: Checksum incorrect, expected " + std::to_string(expected));
    raw.erase(comma);
  }
  std::string upper = raw;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const size_t comma = upper.find(',');
  std::string name = upper.substr(0, comma);
  Args args(comma == std::string::npos ? "" : upper.substr(comma));
  std::string err;
  auto arg = [&](bool required, long long lo, long long hi) {
    return err.empty() ? args.next(required, lo, hi, &err) : std::nullopt;
  };
  auto finish_args = [&]() {
    if (err.empty()) err = args.trailing();
    if (!err.empty()) error(name, err);
    return err.empty();
  };
  const bool motion = name == "LM" || name == "LT" || name == "L3" || name == "T3" ||
                      name == "SM" || name == "XM" || name == "SP" || name == "EM";
  parse_until_ = tick_ + ticks_of(motion ? (name == "SM" || name == "XM" ? cfg_.parse_simple_s
                                                                         : cfg_.parse_motion_s)
                                         : cfg_.parse_query_s);
  auto unknown = [&]() {
    char hex[8];
    std::string codes;
    const std::string two = name.substr(0, 2);
    for (char c : two) {
      std::snprintf(hex, sizeof hex, "%02X", static_cast<unsigned char>(c));
      codes += hex;
    }
    error(two, "!8 Err: Unknown command '" + two + ":" + codes + "'");
  };
  auto queue = [&](Entry e) {
    e.line = line_;
    if (power_lost_) {
      // The drivers have no power: the command is taken and answered, nothing moves.
      ok(name);
      return;
    }
    if (!enqueue(e)) {
      blocked_ = std::move(e);  // the parser spins here; the port is not read meanwhile
      blocked_name_ = name;
      return;
    }
    ok(name);
  };

  if (name == "V") {
    if (!finish_args()) return;
    reply("V", "EBBv13_and_above EB Firmware Version " + cfg_.firmware, kNorm);
  } else if (name == "LM" || name == "L3" || name == "LT" || name == "T3") {
    if (!version_at_least(2, 7, 0) ||
        ((name == "L3" || name == "T3") && !version_at_least(3, 0, 0)))
      return unknown();
    ebb::LowLevelArgs a;
    a.timed = name == "LT" || name == "T3";
    const bool jerk = name == "L3" || name == "T3";
    if (a.timed) a.intervals = uint32_t(arg(true, 0, kU32Hi).value_or(0));
    for (int k = 0; k < 2; ++k) {
      a.rate[k] = int32_t(arg(true, kI32Lo, kI32Hi).value_or(0));
      if (!a.timed) a.steps[k] = int32_t(arg(true, kI32Lo, kI32Hi).value_or(0));
      a.accel[k] = int32_t(arg(true, kI32Lo, kI32Hi).value_or(0));
      if (jerk) a.jerk[k] = int32_t(arg(true, kI32Lo, kI32Hi).value_or(0));
    }
    if (auto c = arg(false, 0, kU32Hi)) a.clear = uint32_t(*c);
    if (!finish_args()) return;
    std::string why;
    auto q = ebb::queue_low_level(a, test_mode_, limit_checks_, &why);
    if (!q) {
      error(name, "!6 Err: Invalid parameter value");
      return;
    }
    queue(Entry{*q});
  } else if (name == "SM" || name == "XM") {
    const long long d = arg(true, 0, kU32Hi).value_or(0);
    long long s1 = arg(true, kI32Lo, kI32Hi).value_or(0);
    long long s2 = arg(name == "XM", kI32Lo, kI32Hi).value_or(0);
    const long long clear = arg(false, 0, kU32Hi).value_or(0);
    if (!finish_args()) return;
    if (name == "XM") {
      const long long a = s1, b = s2;
      s1 = a + b;
      s2 = a - b;
    }
    std::string why;
    auto q = ebb::queue_simple(uint32_t(d), int32_t(s1), int32_t(s2), uint32_t(clear),
                               limit_checks_, &why);
    if (!q) {
      error(name, "!0 Err: " + why);
      return;
    }
    queue(Entry{*q});
  } else if (name == "SP") {
    const long long v = arg(true, 0, 3).value_or(0);
    const long long ms = arg(false, 0, 65535).value_or(0);
    arg(false, 0, 7);
    if (!finish_args()) return;
    if (v >= 2) {  // immediate lift (3 also lowers Servo_Max to Servo_Min)
      if (v == 3) servo_max_ = servo_min_;
      pen_up_cmd_ = true;
      servo_target_ = servo_min_;
      servo_rate_ = rate_up_;
      if (servo_rate_ == 0) servo_pos_ = servo_target_;
      ok(name);
      return;
    }
    pen_up_cmd_ = v == 1;
    Entry e;
    e.move.kind = ebb::QueuedMove::Kind::delay;
    e.move.delay_ticks = uint32_t(ms) * 25u;
    e.servo = true;
    e.servo_target = v == 1 ? servo_min_ : servo_max_;
    e.servo_rate = v == 1 ? rate_up_ : rate_down_;
    queue(e);
  } else if (name == "EM") {
    const long long e1 = arg(true, 0, 5).value_or(0);
    arg(false, 0, 5);
    if (!finish_args()) return;
    motors_enabled_ = e1 != 0;
    // EM clears the step counters and accumulators (the firmware does it when EM runs).
    isr_.set_position(0, 0);
    isr_.clear_accumulators();
    ok(name);
  } else if (name == "CS") {
    if (!finish_args()) return;
    isr_.set_position(0, 0);
    isr_.clear_accumulators();
    ok(name);
  } else if (name == "ES") {
    arg(false, 0, 1);
    if (!finish_args()) return;
    const bool interrupted = isr_.busy() || !fifo_.empty() || blocked_;
    isr_.abort();
    fifo_.clear();
    blocked_.reset();
    isr_has_entry_ = false;
    starving_ = false;
    reply("ES", interrupted ? "1" : "0", "\n\rOK\r\n");
  } else if (name == "QG") {
    if (!finish_args()) return;
    char hex[8];
    std::snprintf(hex, sizeof hex, "%02X", status_byte(true));
    reply("QG", hex, kNorm);
  } else if (name == "QM") {
    if (!finish_args()) return;
    const int s = status_byte(false);
    char buf[32];
    std::snprintf(buf, sizeof buf, "QM,%d,%d,%d,%d", (s >> 3) & 1, (s >> 2) & 1, (s >> 1) & 1,
                  s & 1);
    send(std::string(buf) + (future_ ? "\n" : kRev), now_s_);
  } else if (name == "QS") {
    if (!finish_args()) return;
    reply("QS", std::to_string(isr_.position(0)) + "," + std::to_string(isr_.position(1)),
          "\n\rOK\r\n");
  } else if (name == "QB") {
    if (!finish_args()) return;
    const bool b = button_latched_;
    button_latched_ = false;
    reply("QB", b ? "1" : "0", "\r\nOK\r\n");
  } else if (name == "QP") {
    if (!finish_args()) return;
    reply("QP", pen_up_cmd_ ? "1" : "0", "\n\rOK\r\n");
  } else if (name == "QE") {
    if (!finish_args()) return;
    const char* m = motors_enabled_ ? "16" : "0";
    reply("QE", std::string(m) + "," + m, "\r\nOK\r\n");
  } else if (name == "QR") {
    if (!finish_args()) return;
    reply("QR", "1", "\n\rOK\r\n");
  } else if (name == "QU") {
    const long long p = arg(true, 0, 255).value_or(0);
    if (!finish_args()) return;
    if (!version_at_least(3, 0, 0)) return unknown();
    std::string v;
    if (p == 2)
      v = std::to_string(cfg_.fifo_max);
    else if (p == 3)
      v = std::to_string(fifo_len_);
    else if (p == 6)
      v = std::to_string(fifo_.size());
    else if (p == 60)
      v = std::to_string(power_threshold_);
    else if (p == 61)
      v = "0";
    else if (p == 200)
      v = std::to_string(isr_.acc(0)) + "," + std::to_string(isr_.acc(1));
    else {
      error(name, "!6 Err: Invalid parameter value");
      return;
    }
    reply("QU", future_ ? v : "QU," + v, "\r\nOK\r\n");  // legacy keeps the QU, too
  } else if (name == "CU") {
    const long long p = arg(true, 0, 65535).value_or(0);
    const long long v = arg(true, -32768, 32767).value_or(0);
    if (!finish_args()) return;
    if (p == 10) {
      // The reply is made before the mode changes: legacy -> "\n", future -> "CUOK\r\n".
      send(future_ ? (v ? "CU\n" : "CUOK\r\n") : (v ? "\n" : kOk), now_s_);
      future_ = v != 0;
      return;
    }
    if (p == 4) {
      if (!version_at_least(3, 0, 0) || v < 1) {
        error(name, "!6 Err: Invalid parameter value");
        return;
      }
      // The firmware waits for the FIFO and the ISR to empty before resizing; so does this.
      fifo_len_ = int(std::min<long long>(v, cfg_.fifo_max));
    } else if (p == 1) {
      ok_replies_ = v != 0;
    } else if (p == 2) {
      limit_checks_ = v != 0;
    } else if (p == 60) {
      power_threshold_ = int(v);
    } else if (p == 54) {
      ok(name);
      checksums_ = v != 0;
      return;
    } else if (p == 251) {
      test_mode_ = v != 0;
    }
    ok(name);
  } else if (name == "SC") {
    const long long p = arg(true, 0, 255).value_or(0);
    const long long v = arg(true, 0, 65535).value_or(0);
    if (!finish_args()) return;
    if (p == 4) servo_min_ = int(v);
    if (p == 5) servo_max_ = int(v);
    if (p == 10) rate_up_ = rate_down_ = int(v);
    if (p == 11) rate_up_ = int(v);
    if (p == 12) rate_down_ = int(v);
    if (p == 4 && pen_up_cmd_ && servo_rate_ == 0) servo_pos_ = servo_target_ = servo_min_;
    ok(name);
  } else if (name == "SR") {
    arg(true, 0, kU32Hi);
    arg(false, 0, 1);
    if (!finish_args()) return;
    ok(name);
  } else if (name == "R") {
    if (!finish_args()) return;
    ok(name);
    reset_board(false);
    --stats_.resets;  // an asked-for reset is not a fault
  } else {
    unknown();
  }
}

}  // namespace burin::sim
