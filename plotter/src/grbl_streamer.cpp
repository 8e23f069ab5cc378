#include "burin/plotter/grbl_streamer.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>

#include "burin/machine/grbl_codes.hpp"
#include "burin/machine/profile.hpp"
#include "burin/plotter/path_watch.hpp"
#include "elapsed.hpp"
#include "reply_reader.hpp"
#include "session_base.hpp"

namespace burin::plotter {

namespace {

using detail::Clock;
using detail::ms_since;
using detail::ReplyReader;

constexpr int kWriteTimeoutMs = 5000;  // no flow control on GRBL: a blocked write is a dead link
constexpr int kReadSliceMs = 20;       // longest sleep between checks of controls and polls
constexpr int kHaltTimeoutMs = 10000;  // hold must come to a stop within this

bool is_banner(const std::string& line) {
  return line.find("Grbl ") != std::string::npos;
}

// One line queued for the device. job_index -1: preamble or the final sync.
struct Outgoing {
  std::string text;
  long job_index = -1;
  bool sync = false;  // GRBL executes everything before it prior to acknowledging it
  double dwell = 0;   // s the line keeps the machine still (G4 P)
};

// The GRBL profile the protocol reader uses for bare lines (their pen state is not needed).
const machine::MachineProfile& reader_profile() {
  static const machine::MachineProfile profile;
  return profile;
}

machine::LineMeaning read_bare(const std::string& text) {
  machine::ReadState state;
  return machine::machine_dialect(machine::Dialect::grbl).read_line(text, reader_profile(), state);
}

class GrblSession : detail::SessionBase {
 public:
  GrblSession(Port& port, const std::vector<machine::OutputLine>& lines, const GrblOptions& options,
              const StreamHooks& hooks)
      : SessionBase(port, lines, options.first_line, hooks), opt_(options), reader_(port) {
    rx_ = options.rx_buffer;
    blocks_ = options.planner_blocks;
  }

  StreamReport run() {
    const auto start = Clock::now();
    if (connect()) stream();
    report_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    report_.rx_buffer = static_cast<std::size_t>(rx_);
    return report_;
  }

 private:
  bool send(const std::string& bytes) {
    const PortStatus s = port_.write(bytes, kWriteTimeoutMs);
    return s == PortStatus::ok || port_failed(s);
  }

  // --- connect --------------------------------------------------------------------------
  bool connect() {
    port_.flush();
    if (!send("\x18")) return false;
    const auto deadline = Clock::now() + std::chrono::milliseconds(opt_.banner_timeout_ms);
    bool banner = false;
    while (!banner) {
      const long left = -ms_since(deadline);
      if (left <= 0)
        return stop(StreamStatus::connect_failed,
                    "no GRBL banner within " + std::to_string(opt_.banner_timeout_ms) +
                        " ms after a soft reset (is it a GRBL device, at this baud rate?)");
      std::string line;
      const PortStatus s = reader_.next_line(static_cast<int>(left), &line);
      if (s == PortStatus::timeout) continue;
      if (s != PortStatus::ok) return port_failed(s);
      if (is_banner(line)) {
        banner = true;
        log("device: " + line);
      }
    }
    if (!send("$I\n")) return false;
    for (;;) {
      std::string line;
      const PortStatus s = reader_.next_line(2000, &line);
      if (s == PortStatus::timeout) {
        log("no reply to $I; assuming RX buffer " + std::to_string(rx_) + " bytes");
        break;
      }
      if (s != PortStatus::ok) return port_failed(s);
      if (line.starts_with("[MSG:") && line.find("unlock") != std::string::npos) locked_ = true;
      if (parse_grbl_opt(line, &blocks_, &rx_))
        log("device: planner " + std::to_string(blocks_) + " blocks, RX buffer " +
            std::to_string(rx_) + " bytes");
      if (line == "ok" || line.starts_with("error:")) break;
    }
    budget_ = opt_.rx_budget > 0 ? opt_.rx_budget : std::max(1, rx_ - 1);
    log("keeping at most " + std::to_string(budget_) + " bytes in flight");
    if (locked_ && opt_.unlock) return unlock();
    if (locked_)
      return stop(StreamStatus::alarm,
                  "the device is in alarm lock after reset; check the machine, then home it "
                  "($H) or run again with --unlock (sends $X)");
    return true;
  }

  // $X: the user checked the machine after an alarm and asked for the lock to be lifted.
  bool unlock() {
    if (!send("$X\n")) return false;
    for (;;) {
      std::string line;
      const PortStatus s = reader_.next_line(opt_.dead_link_ms, &line);
      if (s == PortStatus::timeout)
        return stop(StreamStatus::no_response,
                    "no answer to $X (unlock) within " + std::to_string(opt_.dead_link_ms) + " ms");
      if (s != PortStatus::ok) return port_failed(s);
      if (line.starts_with("error:"))
        return stop(StreamStatus::alarm,
                    "the device refused $X (unlock): " + line + " " +
                        machine::grbl_error_description(std::atoi(line.c_str() + 6)));
      if (line == "ok") break;
    }
    locked_ = false;
    log("alarm lock lifted ($X)");
    return true;
  }

  // --- streaming ------------------------------------------------------------------------
  // What each line does comes with it (a bare line is read once, by the protocol reader).
  void build_queue() {
    // One reader state through the preamble and the job, as the device reads them.
    machine::ReadState state;
    for (const std::string& p : opt_.preamble) {
      const machine::LineMeaning k =
          machine::machine_dialect(machine::Dialect::grbl).read_line(p, reader_profile(), state);
      queue_.push_back({p, -1, k.synchronises, k.dwell_seconds});
      watch_.add(k);
    }
    for (std::size_t i = opt_.first_line; i < lines_.size(); ++i) {
      const machine::LineMeaning k = machine::meaning_of(lines_[i], reader_profile(), state);
      queue_.push_back({lines_[i].text, static_cast<long>(i), k.synchronises, k.dwell_seconds});
      watch_.add(k);
    }
    // Final sync: its ok means everything was drawn.
    machine::LineMeaning sync;
    sync.known = sync.synchronises = true;
    queue_.push_back({"G4 P0", -1, true, 0});
    watch_.add(sync);
  }

  void stream() {
    build_queue();
    std::size_t& next = sent_;
    watching_ = true;
    last_poll_ = Clock::now();
    std::string batch;
    for (;;) {
      if (!handle_control()) return;
      batch.clear();
      while (!paused_ && next < queue_.size()) {
        const std::size_t len = queue_[next].text.size() + 1;
        const bool room = opt_.protocol == GrblProtocol::send_response
                              ? inflight_.empty()
                              : inflight_.empty() || inflight_bytes_ + len <= std::size_t(budget_);
        if (!room) break;
        batch += queue_[next].text;
        batch += '\n';
        inflight_.push_back(next);
        inflight_bytes_ += len;
        if (queue_[next].job_index >= 0) report_.bytes_sent += len;
        ++next;
      }
      if (!batch.empty() && first_byte_ == Clock::time_point{}) first_byte_ = Clock::now();
      if (!batch.empty() && !send(batch)) return;
      if (next == queue_.size() && inflight_.empty()) break;
      if (!service(kReadSliceMs)) return;
    }
    watching_ = false;
    wait_for_idle();
  }

  // Status poll, read, dispatch, dead-link check. false once the job has to stop.
  bool service(int wait_ms) {
    if (ms_since(last_poll_) >= opt_.status_period_ms) {
      if (!send("?")) return false;
      last_poll_ = Clock::now();
    }
    const PortStatus s = reader_.pump(wait_ms);
    if (s != PortStatus::ok && s != PortStatus::timeout) return port_failed(s);
    while (reader_.has_line())
      if (!dispatch(reader_.pop_line())) return false;
    if (ms_since(reader_.last_byte()) > opt_.dead_link_ms)
      return stop(StreamStatus::no_response,
                  "no reply from the device for " + std::to_string(opt_.dead_link_ms) +
                      " ms despite status polls: the link is dead" + where());
    return check_stall();
  }

  // Lines outstanding while the device says it is not moving: it never received them whole
  // (a lost byte leaves a line unterminated, or merges two). No ok will ever come, so waiting
  // on would hold the pen on the paper forever. A dwell in flight may keep it still that long.
  bool check_stall() {
    if (inflight_.empty() || still_since_ == Clock::time_point{}) return true;
    double dwell_ms = 0;
    for (const std::size_t i : inflight_) dwell_ms += queue_[i].dwell * 1000;
    const long still_ms = ms_since(still_since_);
    if (still_ms <= opt_.stall_ms + static_cast<long>(dwell_ms)) return true;
    stop(StreamStatus::stalled,
         std::to_string(inflight_.size()) + " line" + (inflight_.size() == 1 ? " was" : "s were") +
             " sent but never acknowledged" + where() + ", and the device has reported " + state_ +
             " without moving for " + std::to_string(still_ms) +
             " ms: bytes were probably lost on the link (noise, or an RX overrun; try a "
             "smaller --rx-buffer)");
    halt();
    return false;
  }

  std::string where() const {
    if (inflight_.empty()) return "";
    const Outgoing& o = queue_[inflight_.front()];
    return o.job_index >= 0 ? " (waiting for line " + std::to_string(o.job_index + 1) + ")" : "";
  }

  void acknowledge() {
    still_since_ = {};
    const std::size_t q = inflight_.front();
    acked_q_ = q + 1;
    // The oldest line the device may still be executing: after a synchronising line's ok,
    // that line itself; else the planner holds at most `blocks` moving lines up to q, and the
    // stepper may still be finishing the moving line before them. Lines that do not move take
    // no planner block, so the window counts moving lines.
    if (queue_[q].sync) {
      held_from_ = q;
    } else {
      std::size_t i = q + 1, moving = 0;
      while (i > held_from_ && moving <= static_cast<std::size_t>(blocks_))
        moving += watch_.moves(--i);
      if (moving > static_cast<std::size_t>(blocks_)) held_from_ = i;
    }
    const Outgoing& o = queue_[q];
    inflight_bytes_ -= o.text.size() + 1;
    inflight_.pop_front();
    std::size_t acked = report_.lines_acked, certain = report_.lines_certain;
    if (o.job_index >= 0) {
      acked = static_cast<std::size_t>(o.job_index) + 1;
      report_.stream_seconds = std::chrono::duration<double>(Clock::now() - first_byte_).count();
    }
    if (o.sync) {
      certain = acked;
    } else {
      // An ok means parsed into the planner, not drawn: up to `blocks` acknowledged lines may
      // still be queued, plus the one executing.
      const std::size_t window = static_cast<std::size_t>(blocks_) + 1;
      if (acked > window + opt_.first_line) certain = std::max(certain, acked - window);
    }
    update_counts(acked, certain);
  }

  void update_counts(std::size_t acked, std::size_t certain) {
    if (acked == report_.lines_acked && certain == report_.lines_certain) return;
    report_.lines_acked = acked;
    report_.lines_certain = certain;
    if (hooks_.on_progress) hooks_.on_progress(acked, certain);
  }

  bool dispatch(const std::string& line) {
    if (line == "ok") {
      if (inflight_.empty()) return true;  // e.g. the ok of a line sent before a reset
      acknowledge();
      return true;
    }
    if (line.starts_with("error:")) return on_error(std::atoi(line.c_str() + 6));
    if (line.starts_with("ALARM:")) {
      const int code = std::atoi(line.c_str() + 6);
      report_.device_code = code;
      return stop(StreamStatus::alarm, "ALARM:" + std::to_string(code) + " " +
                                           machine::grbl_alarm_description(code) + where() +
                                           "; check the machine, then resume with --unlock "
                                           "(sends $X)");
    }
    if (is_banner(line))
      return stop(StreamStatus::device_reset, "the device restarted mid-job (\"" + line +
                                                  "\"): everything in flight is lost" + where());
    if (line.starts_with("<")) {
      on_status(line);
      return check_path(line);
    }
    if (line.starts_with("[")) {
      log("device: " + line);
      return true;
    }
    return stop(StreamStatus::garbled_reply, "unrecognised reply \"" + detail::printable(line) +
                                                 "\"" + where() +
                                                 ": acknowledgements can no longer be counted");
  }

  bool on_error(int code) {
    if (inflight_.empty()) return true;
    still_since_ = {};
    const Outgoing& o = queue_[inflight_.front()];
    const std::string text = o.text;
    const long index = o.job_index;
    const std::string what =
        "error:" + std::to_string(code) + " " + machine::grbl_error_description(code) + " at " +
        (index >= 0 ? "line " + std::to_string(index + 1) : std::string("a setup line")) + ": " +
        text;
    if (opt_.on_error == ErrorPolicy::skip) {
      ++report_.errors_skipped;
      log(what + " (skipped: --on-error continue)");
      acknowledge();
      return true;
    }
    report_.device_code = code;
    report_.failed_line = index;
    report_.failed_text = text;
    inflight_bytes_ -= text.size() + 1;
    inflight_.pop_front();
    stop(StreamStatus::device_error, what);
    halt();
    return false;
  }

  void on_status(const std::string& line) {
    const std::size_t bar = line.find_first_of("|>");
    state_ = line.substr(1, bar == std::string::npos ? std::string::npos : bar - 1);
    if (state_.starts_with("Hold") && !paused_ && !program_hold_) {
      // Not our feed hold: the program paused (M0, e.g. for a pen change).
      program_hold_ = true;
      log("the device paused the program (M0): change the pen, then press space or send "
          "SIGUSR2 to continue");
      if (hooks_.on_program_pause) hooks_.on_program_pause();
    }
    // Bf:<free planner blocks>,<free rx bytes>: an idle device with a free planner has
    // executed everything it acknowledged.
    const std::size_t bf = line.find("Bf:");
    const bool planner_empty =
        bf != std::string::npos && std::atoi(line.c_str() + bf + 3) >= blocks_;
    if (planner_empty && state_.starts_with("Idle")) {
      update_counts(report_.lines_acked, report_.lines_acked);
      if (acked_q_ > 0) held_from_ = std::max(held_from_, acked_q_ - 1);
    }
    // Not moving: Idle, or (where Bf: is reported) an empty planner at an unchanged position.
    // A hold (ours, or M0's) is waiting for the user, not stalled.
    const std::string mpos = field(line, "MPos:");
    const bool held = paused_ || program_hold_ || state_.starts_with("Hold");
    const bool still =
        !held && (state_ == "Idle" || (planner_empty && !mpos.empty() && mpos == last_mpos_));
    last_mpos_ = mpos;
    if (!still) still_since_ = {};
    if (still && still_since_ == Clock::time_point{}) still_since_ = Clock::now();
  }

  // The status position against the path of the lines the device holds (path_watch.hpp).
  // false once the job has to stop: the device is drawing something that was never sent.
  bool check_path(const std::string& line) {
    if (!watching_ || opt_.path_tolerance_mm <= 0 || sent_ == 0) return true;
    Vec2 wco;
    if (parse_xy(field(line, "WCO:"), &wco)) wco_ = wco, have_wco_ = true;
    const bool moving_state =
        state_.starts_with("Run") || state_.starts_with("Idle") || state_.starts_with("Hold");
    if (!moving_state) return true;  // Alarm, Door, Check mode, ...: not following the job
    Vec2 p;
    if (!parse_xy(field(line, "WPos:"), &p)) {
      // MPos: work position = MPos - WCO. GRBL sends WCO in its first report after a reset
      // and every 10-30 after; without one the work position is not known: no check.
      if (!have_wco_ || !parse_xy(field(line, "MPos:"), &p)) return true;
      p = p - wco_;
    }
    const double d = watch_.distance(p, held_from_, sent_ - 1);
    if (d < 0 || d <= opt_.path_tolerance_mm) return true;
    // Resume from the oldest line the device may have been executing: the corrupted line is
    // at or after it.
    std::size_t certain = std::min(report_.lines_certain, lines_.size());
    for (std::size_t q = held_from_; q < sent_; ++q)
      if (queue_[q].job_index >= 0) {
        certain = std::min(certain, static_cast<std::size_t>(queue_[q].job_index));
        break;
      }
    update_counts(report_.lines_acked, std::max(certain, opt_.first_line));
    char at[200];
    std::snprintf(at, sizeof at,
                  "status position X%.3f Y%.3f is %.2f mm off the path of the %zu lines the "
                  "device holds (",
                  p.x, p.y, d, sent_ - held_from_);
    stop(StreamStatus::off_path, std::string(at) + held_range() + "tolerance " +
                                     format_tolerance() +
                                     " mm): a line was corrupted on the link (a byte lost or "
                                     "changed in a number; GRBL has no checksum)");
    halt();
    return false;
  }

  std::string held_range() const {
    long lo = -1, hi = -1;
    for (std::size_t q = held_from_; q < sent_; ++q)
      if (queue_[q].job_index >= 0) {
        if (lo < 0) lo = queue_[q].job_index;
        hi = queue_[q].job_index;
      }
    if (lo < 0) return "";
    return "job lines " + std::to_string(lo + 1) + "-" + std::to_string(hi + 1) + "; ";
  }

  std::string format_tolerance() const {
    char b[32];
    std::snprintf(b, sizeof b, "%g", opt_.path_tolerance_mm);
    return b;
  }

  // "x,y[,z...]" -> x, y; false if the text is not two numbers.
  static bool parse_xy(const std::string& text, Vec2* out) {
    if (text.empty()) return false;
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != ',') return false;
    const char* y_from = end + 1;
    const double y = std::strtod(y_from, &end);
    if (end == y_from) return false;
    *out = {x, y};
    return true;
  }

  static std::string field(const std::string& status, const char* name) {
    const std::size_t at = status.find(name);
    if (at == std::string::npos) return "";
    const std::size_t from = at + std::char_traits<char>::length(name);
    return status.substr(from, status.find_first_of("|>", from) - from);
  }

  // --- control --------------------------------------------------------------------------
  bool handle_control() {
    if (!hooks_.poll_control) return true;
    ControlRequest r = hooks_.poll_control();
    if (r == ControlRequest::toggle)
      r = paused_ || program_hold_ ? ControlRequest::resume : ControlRequest::pause;
    switch (r) {
      case ControlRequest::pause:
        if (paused_) return true;
        log("feed hold (!)");
        paused_ = true;
        return send("!");
      case ControlRequest::resume:
        if (!paused_ && !program_hold_) return true;
        log("cycle start (~)");
        paused_ = program_hold_ = false;
        return send("~");
      case ControlRequest::abort:
        // The status description says "aborted by the user"; the message adds where and how.
        stop(StreamStatus::aborted, "job stopped" + where());
        halt();
        return false;
      case ControlRequest::toggle:
      case ControlRequest::none:
        break;
    }
    return true;
  }

  // Waits (bounded) until a status reply satisfies done(). Keeps reading; false on failure.
  template <class Done>
  bool await_state(int timeout_ms, Done done) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    state_.clear();
    while (Clock::now() < deadline) {
      if (ms_since(last_poll_) >= opt_.status_period_ms) {
        if (port_.write("?", kWriteTimeoutMs) != PortStatus::ok) return false;
        last_poll_ = Clock::now();
      }
      const PortStatus s = reader_.pump(kReadSliceMs);
      if (s != PortStatus::ok && s != PortStatus::timeout) return false;
      while (reader_.has_line()) {
        const std::string line = reader_.pop_line();
        if (line.starts_with("<")) on_status(line);
        if (done(line)) return true;
      }
    }
    return false;
  }

  // Feed hold, wait for the stop, soft reset, pen up. The report's status is already set;
  // this only adds what happened to the message. Everything in flight is discarded.
  void halt() {
    port_.write("!", kWriteTimeoutMs);
    const bool held = await_state(kHaltTimeoutMs, [&](const std::string&) {
      return state_.starts_with("Hold:0") || state_.starts_with("Idle") ||
             state_.starts_with("Alarm");
    });
    port_.write("\x18", kWriteTimeoutMs);
    inflight_.clear();
    inflight_bytes_ = 0;
    bool alarm = false;
    const bool reset = await_state(opt_.banner_timeout_ms, [&](const std::string& line) {
      if (line.starts_with("ALARM:") || line.find("unlock") != std::string::npos) alarm = true;
      return is_banner(line);
    });
    // A reset while still moving costs GRBL its position (ALARM:3): then unlock to lift.
    reader_.clear();
    if (alarm) port_.write("$X\n", kWriteTimeoutMs);
    port_.write(opt_.pen_up + "\n", kWriteTimeoutMs);
    int oks_expected = alarm ? 2 : 1;
    const bool lifted = await_state(opt_.dead_link_ms, [&](const std::string& line) {
      return (line == "ok" || line.starts_with("error:")) && --oks_expected == 0;
    });
    report_.message += held && reset ? "; device halted (feed hold, soft reset)"
                                     : "; could not confirm the device halted";
    report_.message += lifted ? ", pen lifted" : ", pen lift not confirmed";
  }

  void wait_for_idle() {
    const bool idle =
        await_state(kHaltTimeoutMs, [&](const std::string&) { return state_.starts_with("Idle"); });
    if (!idle && report_.status == StreamStatus::ok) {
      stop(StreamStatus::no_response, "all lines acknowledged but the device never reported Idle");
      return;
    }
    update_counts(report_.lines_acked, report_.lines_acked);
  }

  const GrblOptions& opt_;
  ReplyReader reader_;
  int rx_, blocks_;
  int budget_ = 127;                 // bytes kept in flight at most (character counting)
  std::string last_mpos_;            // MPos of the last status report
  Clock::time_point still_since_{};  // first of the current run of "not moving" reports
  bool locked_ = false, paused_ = false, program_hold_ = false;
  std::string state_;
  std::vector<Outgoing> queue_;
  std::deque<std::size_t> inflight_;  // indices into queue_, oldest first
  std::size_t inflight_bytes_ = 0;
  PathWatch watch_;            // the path of queue_, line by line
  std::size_t sent_ = 0;       // queue_ entries written to the port
  std::size_t acked_q_ = 0;    // queue_ entries acknowledged
  std::size_t held_from_ = 0;  // oldest queue_ entry the device may still be executing
  bool watching_ = false;      // streaming the job (not connecting, halting or draining)
  Vec2 wco_{};                 // work coordinate offset from the last WCO: field
  bool have_wco_ = false;
  Clock::time_point last_poll_;
  Clock::time_point first_byte_{};
};

}  // namespace

bool grbl_line_synchronises(const std::string& line) {
  return read_bare(line).synchronises;
}

double grbl_dwell_seconds(const std::string& line) {
  return read_bare(line).dwell_seconds;
}

bool parse_grbl_opt(const std::string& line, int* blocks, int* rx) {
  if (!line.starts_with("[OPT:")) return false;
  const std::size_t c1 = line.find(',');
  if (c1 == std::string::npos) return false;
  const std::size_t c2 = line.find(',', c1 + 1);
  if (c2 == std::string::npos) return false;
  const int b = std::atoi(line.c_str() + c1 + 1);
  const int r = std::atoi(line.c_str() + c2 + 1);
  if (b <= 0 || r <= 0) return false;
  *blocks = b;
  *rx = r;
  return true;
}

StreamReport stream_grbl(Port& port, const std::vector<machine::OutputLine>& lines,
                         const GrblOptions& options, const StreamHooks& hooks) {
  return GrblSession(port, lines, options, hooks).run();
}

}  // namespace burin::plotter
