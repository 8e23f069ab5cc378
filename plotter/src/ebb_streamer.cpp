// EBB streaming session (ebb_streamer.hpp): connect, stream with a bounded window of
// unanswered commands, poll, and stop cleanly (pen up, QS read back) on every fault.
#include "burin/plotter/ebb_streamer.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <thread>

#include "elapsed.hpp"
#include "session_base.hpp"

namespace burin::plotter {

std::string with_ebb_checksum(const std::string& command) {
  unsigned sum = 0;
  for (unsigned char c : command) sum += c;
  return command + "," + std::to_string((0x100u - (sum & 0xFFu)) & 0xFFu);
}

namespace {

using detail::Clock;
using detail::ms_since;

std::string name_of(const std::string& command) {
  std::string n = command.substr(0, command.find(','));
  for (char& c : n) c = char(std::toupper(static_cast<unsigned char>(c)));
  return n;
}

bool version_at_least(const int v[3], int major, int minor) {
  return v[0] != major ? v[0] > major : v[1] >= minor;
}

class EbbSession : detail::SessionBase {
 public:
  EbbSession(Port& port, const std::vector<machine::OutputLine>& lines, const EbbOptions& o,
             const StreamHooks& hooks)
      : SessionBase(port, lines, o.first_line, hooks), o_(o) {
    certain_ = report_.lines_certain;
  }

  StreamReport run(EbbBoardState* board) {
    const auto t0 = Clock::now();
    stream();
    // A line whose answer a stall swallowed but which QS shows done counts as acknowledged.
    report_.lines_acked = std::max(report_.lines_acked, std::min(certain_, lines_.size()));
    report_.lines_certain = std::min(certain_, report_.lines_acked);
    report_.seconds = double(ms_since(t0)) / 1000.0;
    if (board) *board = board_;
    return report_;
  }

 private:
  struct Sent {
    enum class Kind { job, preamble, qg, fifo, sync } kind = Kind::sync;
    std::size_t index = 0;  // job line
    std::string name;
    std::size_t acked_before = 0;  // job lines answered when it was sent (polls)
  };

  // ---- the wire -------------------------------------------------------------------------
  bool write(const std::string& command) {
    const std::string text = (checksums_ ? with_ebb_checksum(command) : command) + "\r";
    const PortStatus s = port_.write(text, o_.stall_ms);
    if (s != PortStatus::ok) {
      if (s == PortStatus::timeout)
        return stop(StreamStatus::stalled, "the board stopped reading the port for " +
                                               std::to_string(o_.stall_ms / 1000) + " s");
      return port_failed(s);
    }
    report_.bytes_sent += text.size();
    return true;
  }
  // One reply line without its CR/LF; false on timeout (*timed_out) or a port failure.
  bool read_line(std::string* line, int timeout_ms, bool* timed_out) {
    *timed_out = false;
    const auto start = Clock::now();
    for (;;) {
      const size_t nl = in_.find('\n');
      if (nl != std::string::npos) {
        std::string l = in_.substr(0, nl);
        in_.erase(0, nl + 1);
        while (!l.empty() && l.front() == '\r') l.erase(0, 1);
        while (!l.empty() && l.back() == '\r') l.pop_back();
        // Legacy "\n\r" endings leave a lone CR: it belongs to the line before.
        *line = l;
        return true;
      }
      const int left = timeout_ms - int(ms_since(start));
      if (left <= 0) {
        *timed_out = true;
        return false;
      }
      char buf[256];
      std::size_t got = 0;
      const PortStatus s = port_.read(buf, sizeof buf, std::min(left, 50), &got);
      if (s == PortStatus::ok)
        in_.append(buf, got);
      else if (s != PortStatus::timeout)
        return port_failed(s);
    }
  }

  bool send(const std::string& command, Sent::Kind kind, std::size_t index = 0) {
    Sent sent;
    sent.kind = kind;
    sent.index = index;
    sent.name = name_of(command);
    sent.acked_before = report_.lines_acked;
    if (!write(command)) return false;
    outstanding_.push_back(sent);
    return true;
  }

  // Reads and acts on the reply to the oldest unanswered command. data: its payload.
  bool take_reply(int timeout_ms, std::string* data = nullptr) {
    const Sent s = outstanding_.front();
    std::string line;
    bool timed_out = false;
    if (!read_line(&line, timeout_ms, &timed_out)) {
      if (timed_out) return stalled(s);
      return false;
    }
    std::string payload;
    bool error = false;
    if (future_) {
      if (line == s.name) {
      } else if (line.rfind(s.name + ",", 0) == 0) {
        payload = line.substr(s.name.size() + 1);
        error = !payload.empty() && payload[0] == '!';
      } else if (line == "OK" || line[0] == '!' ||
                 line.find("Firmware Version") != std::string::npos) {
        // Future-syntax errors carry the command's name ("LM,!8 Err: ..."); a bare OK or
        // "!N Err" is the legacy syntax a rebooted board answers in.
        return board_reset("it answered " + s.name + " in the legacy syntax it boots with");
      } else if (const std::size_t bang = line.find(",!"); bang != std::string::npos) {
        // An error under another name: a byte of the command's name was lost ("L,!9 Err").
        payload = line.substr(bang + 1);
        error = true;
      } else {
        const std::string what = "the board answered '" + line + "' to " + s.name + " (expected " +
                                 s.name + "...); acknowledgements are uncertain";
        if (halt(o_.reply_timeout_ms)) certain_from_steps();
        return stop(StreamStatus::garbled_reply, what);
      }
    } else {
      error = !line.empty() && line[0] == '!';
      if (!error && (s.name == "QS" || s.name == "QU")) {
        payload = line;  // data line, then OK
        std::string ok;
        bool t = false;
        if (!read_line(&ok, timeout_ms, &t)) return t ? stalled(s) : false;
      } else if (!error && (s.name == "QG" || s.name == "V")) {
        payload = line;
      } else if (!error && line != "OK") {
        return stop(StreamStatus::garbled_reply,
                    "the board answered '" + line + "' to " + s.name + " (expected OK)");
      }
      if (s.name == "QU" && payload.rfind("QU,", 0) == 0) payload = payload.substr(3);
    }
    outstanding_.pop_front();
    if (error) return rejected(s, payload.empty() ? line : payload);
    if (data) *data = payload;
    switch (s.kind) {
      case Sent::Kind::job:
        report_.lines_acked = s.index + 1;
        if (hooks_.on_progress) hooks_.on_progress(report_.lines_acked, certain_);
        break;
      case Sent::Kind::qg:
        status_bits(payload);
        break;
      case Sent::Kind::fifo: {
        // Everything answered before QU,6 is parsed; of it, the FIFO still holds `waiting`
        // and one more may be running.
        if (power_) break;  // the board takes commands it cannot run: the count says nothing
        const long waiting = std::strtol(payload.c_str(), nullptr, 10);
        const long done = long(s.acked_before) - waiting - 1;
        if (done > long(certain_)) certain_ = std::size_t(done);
        break;
      }
      case Sent::Kind::preamble:
      case Sent::Kind::sync:
        break;
    }
    return true;
  }

  void status_bits(const std::string& hex) {
    const long bits = std::strtol(hex.c_str(), nullptr, 16);
    last_status_ = int(bits);
    if (bits & 0x20) button_ = true;
    if (bits & 0x40) power_ = true;
  }

  bool drain(int timeout_ms) {
    while (!outstanding_.empty())
      if (!take_reply(timeout_ms)) return false;
    return true;
  }
  // Sends a command and waits for its reply (after all earlier ones).
  bool command(const std::string& c, std::string* data = nullptr,
               Sent::Kind kind = Sent::Kind::sync) {
    if (!send(c, kind)) return false;
    while (outstanding_.size() > 1)
      if (!take_reply(o_.stall_ms)) return false;
    return take_reply(o_.reply_timeout_ms, data);
  }

  // ---- session --------------------------------------------------------------------------
  bool connect() {
    std::string why;
    const PortStatus vs = ebb_firmware_version(port_, o_.reply_timeout_ms, &board_.firmware, &why);
    if (vs == PortStatus::timeout) return stop(StreamStatus::connect_failed, why);
    if (vs != PortStatus::ok) return port_failed(vs);
    int v[3] = {0, 0, 0};
    std::sscanf(board_.firmware.c_str(), "%d.%d.%d", &v[0], &v[1], &v[2]);
    log("EBB firmware " + board_.firmware);
    std::string line;
    bool t = false;
    fw3_ = version_at_least(v, 3, 0);
    if (fw3_) {
      // Future syntax: legacy answers CU,10,1 with a bare "\n", future mode with "CU\n".
      if (!write("CU,10,1")) return false;
      if (!read_line(&line, o_.reply_timeout_ms, &t))
        return t ? stop(StreamStatus::connect_failed, "no answer to CU,10,1") : false;
      future_ = true;
      if (o_.checksums) {
        if (!command("CU,54,1")) return false;
        checksums_ = true;
      }
      std::string max;
      if (!command("QU,2", &max)) return false;
      board_.fifo_depth = std::max(1, std::min(o_.fifo_depth, std::atoi(max.c_str())));
      if (!command("CU,4," + std::to_string(board_.fifo_depth))) return false;
      if (o_.power_threshold > 0) {
        if (!command("CU,60," + std::to_string(o_.power_threshold))) return false;
        if (!command("QG", nullptr, Sent::Kind::sync)) return false;  // clears bit 6
        power_ = button_ = false;
      }
    }
    // One command unanswered at a time: the board answers a motion command once it is in the
    // FIFO, so the FIFO (not the port) holds the moves ahead, and when the board refuses a
    // line nothing after it has reached the board to run out of place.
    window_ = 1;
    return true;
  }

  void stream() {
    if (!connect()) return;
    std::vector<std::string> preamble = o_.preamble;
    std::size_t first = o_.first_line;
    if (o_.resume_from) {
      if (!read_steps()) return;
      const long long at[2] = {board_.steps[0], board_.steps[1]};
      preamble = o_.resume_from(at, &first);
      certain_ = std::max(certain_, first);
      report_.lines_acked = std::max(report_.lines_acked, first);
    }
    for (const std::string& p : preamble)
      if (!pace() || !send(p, Sent::Kind::preamble)) return;
    const auto first_byte = Clock::now();
    auto last_poll = Clock::now();
    std::size_t last_poll_line = first;
    for (std::size_t i = first; i < lines_.size(); ++i) {
      // Also every 64 lines: a fast board (short moves, the simulator) still tells often
      // how far it is.
      if (ms_since(last_poll) >= o_.poll_ms || i - last_poll_line >= 64) {
        last_poll = Clock::now();
        last_poll_line = i;
        if (!send("QG", Sent::Kind::qg)) return;
        if (fw3_ && !send("QU,6", Sent::Kind::fifo)) return;
      }
      if (!pace()) return;
      if (button_) return pause("the PRG button was pressed");
      if (power_) return power_lost();
      if (hooks_.poll_control) {
        const ControlRequest r = hooks_.poll_control();
        if (r == ControlRequest::abort) return abort_job();
        if (r == ControlRequest::pause || r == ControlRequest::toggle)
          return pause("paused from the keyboard");
      }
      // The AxiDraw holds one pen: the line that runs with another pen than the one before
      // (the writer's meaning) waits for the person at the machine to change it.
      if (i > 0 && lines_[i].meaning.pen != lines_[i - 1].meaning.pen && !pen_change(i)) return;
      if (!send(lines_[i].text, Sent::Kind::job, i)) return;
    }
    if (!drain(o_.stall_ms)) return;
    if (power_) return power_lost();
    if (!wait_idle()) return;
    if (power_) return power_lost();
    certain_ = report_.lines_acked;
    report_.stream_seconds = double(ms_since(first_byte)) / 1000.0;
    read_steps();
    if (hooks_.on_progress) hooks_.on_progress(report_.lines_acked, certain_);
  }

  // Waits for room in the window of unanswered commands.
  bool pace() {
    while (outstanding_.size() >= window_)
      if (!take_reply(o_.stall_ms)) return false;
    return true;
  }

  // Until the board has nothing queued or running; bounded: the step position must move at
  // least every stall_ms while it is busy.
  bool wait_idle() {
    auto progress = Clock::now();
    long long last[2] = {0, 0};
    bool have = false;
    for (;;) {
      if (!command("QG", nullptr, Sent::Kind::qg)) return false;
      if ((last_status_ & 0x0F) == 0) return true;
      if (power_) return true;
      std::string qs;
      if (!command("QS", &qs)) return false;
      long long s[2] = {0, 0};
      std::sscanf(qs.c_str(), "%lld,%lld", &s[0], &s[1]);
      if (!have || s[0] != last[0] || s[1] != last[1]) progress = Clock::now();
      have = true;
      last[0] = s[0], last[1] = s[1];
      if (ms_since(progress) > o_.stall_ms)
        return stop(StreamStatus::stalled, "the board stayed busy without moving for " +
                                               std::to_string(o_.stall_ms / 1000) + " s");
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  bool read_steps() {
    std::string qs;
    if (!command("QS", &qs)) return false;
    long long s[2] = {0, 0};
    if (std::sscanf(qs.c_str(), "%lld,%lld", &s[0], &s[1]) == 2) {
      board_.steps[0] = s[0], board_.steps[1] = s[1];
      board_.steps_known = true;
    }
    return true;
  }

  // After an emergency stop: where in the job is the board? Moves run in order, so its QS
  // is on exactly one of the lines in flight: at its end (that line is complete), or strictly
  // inside it (the resume preamble draws that line's remainder from there).
  void certain_from_steps() {
    if (!board_.steps_known || o_.line_end_steps.size() < lines_.size()) return;
    const long long p[2] = {board_.steps[0], board_.steps[1]};
    // The line sent last may have run although its answer never came (a stall).
    const std::size_t sent = std::min(lines_.size(), report_.lines_acked + 1);
    for (std::size_t k = std::max<std::size_t>(certain_, 1); k < sent; ++k) {
      const auto& a = o_.line_end_steps[k - 1];
      const auto& b = o_.line_end_steps[k];
      const double ax = double(b[0] - a[0]), ay = double(b[1] - a[1]);
      const double px = double(p[0] - a[0]), py = double(p[1] - a[1]);
      const double len2 = ax * ax + ay * ay;
      if (len2 == 0) continue;
      const double along = (ax * px + ay * py) / len2;
      const double off = std::fabs(ax * py - ay * px) / std::sqrt(len2);
      if (off > 1.0 || along <= 0 || along > 1) continue;
      certain_ = along >= 1 || (p[0] == b[0] && p[1] == b[1]) ? k + 1 : k;
      return;
    }
  }

  std::string stopped_after() const {
    return "stopped after job line " + std::to_string(std::min(certain_, report_.lines_acked)) +
           " of " + std::to_string(lines_.size()) + " with the pen up; --resume continues";
  }

  // Halts motion now (ES flushes the FIFO), lifts the pen, reads QS back.
  bool halt(int timeout_ms) {
    outstanding_.clear();  // their answers still come, before ES's
    in_.clear();
    if (!write("ES")) return false;
    std::string line;
    bool t = false;
    for (;;) {  // skip the answers of what was in flight, up to ES's own
      if (!read_line(&line, timeout_ms, &t))
        return t ? stop(StreamStatus::no_response, "no answer to ES") : false;
      if (line.rfind("ES", 0) == 0 || line == "0" || line == "1") break;
    }
    if (!future_) {
      if (!read_line(&line, o_.reply_timeout_ms, &t)) return false;  // legacy OK
    }
    if (!command(o_.pen_up)) return false;
    return read_steps();
  }

  void pause(const std::string& why) {
    // Everything sent runs to its end; then the pen goes up.
    if (!drain(o_.stall_ms) || !wait_idle()) return;
    certain_ = report_.lines_acked;
    if (!command(o_.pen_up) || !wait_idle() || !read_steps()) return;
    stop(StreamStatus::paused, "paused: " + why + "; " + stopped_after());
  }

  void power_lost() {
    if (!halt(o_.stall_ms)) return;
    certain_from_steps();
    stop(StreamStatus::power_lost,
         "the board reports its motor power failed (QG bit 6); restore the power; " +
             stopped_after());
  }

  void abort_job() {
    if (!halt(o_.stall_ms)) return;
    certain_from_steps();
    stop(StreamStatus::aborted, "aborted; " + stopped_after());
  }

  // A pen change (docs/ebb.md, "Pen changes"): everything sent runs
  // out, the pen goes up, and the person at the machine is asked, as GRBL's M0 asks; the wait
  // ends when they continue (or the PRG button is pressed), on abort, and at the caller's
  // bound (poll_control answers abort after --pause-limit). The board is polled meanwhile, so
  // a board that goes away ends the wait too.
  bool pen_change(std::size_t i) {
    if (!drain(o_.stall_ms) || !wait_idle()) return false;
    certain_ = report_.lines_acked;
    if (!command(o_.pen_up) || !wait_idle()) return false;
    if (hooks_.on_progress) hooks_.on_progress(report_.lines_acked, certain_);
    if (!hooks_.poll_control) {
      log("pen change before job line " + std::to_string(i + 1) + ": nobody to ask, going on");
      return true;
    }
    log("pen change before job line " + std::to_string(i + 1) + ": waiting with the pen up");
    if (hooks_.on_program_pause) hooks_.on_program_pause();
    auto last_poll = Clock::now();
    for (;;) {
      const ControlRequest r = hooks_.poll_control();
      if (r == ControlRequest::abort) {
        abort_job();
        return false;
      }
      if (r == ControlRequest::resume || r == ControlRequest::toggle) return true;
      if (ms_since(last_poll) >= o_.poll_ms) {
        last_poll = Clock::now();
        if (!command("QG", nullptr, Sent::Kind::qg)) return false;
        if (power_) {
          power_lost();
          return false;
        }
        if (button_) {  // the PRG button continues, as on the AxiDraw's own software
          button_ = false;
          return true;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  // The board rebooted (a power glitch, a reset): it answers in the legacy syntax it boots
  // with, its FIFO and step count (QS 0,0) are gone and its motors are released, so where the
  // carriage stands is unknown. The servo set-up goes again (the reboot set its positions to
  // the defaults) with the pen up and the motors left off, so the carriage can be moved home
  // by hand; --resume then starts from the home corner (docs/ebb.md, "Reset").
  bool board_reset(const std::string& evidence) {
    future_ = checksums_ = fw3_ = false;
    outstanding_.clear();
    // The answers to what was still in flight (legacy errors for checksummed commands) go.
    std::string line;
    bool t = false;
    while (read_line(&line, 200, &t)) {
    }
    if (report_.status != StreamStatus::ok) return false;
    in_.clear();
    bool lifted = true;
    for (std::size_t k = 0; k < lines_.size() && lines_[k].meaning.moves.empty(); ++k)
      if (name_of(lines_[k].text) != "EM") lifted = lifted && command(lines_[k].text);
    lifted = lifted && command(o_.pen_up) && command("EM,0,0");
    if (report_.status != StreamStatus::ok) return false;
    if (lifted) read_steps();
    return stop(StreamStatus::device_reset,
                "the board reset (" + evidence +
                    "): the moves it held and its step position are lost; " +
                    std::string(lifted ? "the pen is up and the motors are off"
                                       : "the pen could not be lifted") +
                    "; move the carriage to its home corner by hand, then --resume draws from "
                    "job line " +
                    std::to_string(std::min(certain_, report_.lines_acked) + 1) + " of " +
                    std::to_string(lines_.size()));
  }

  // The link is gone (unplugged, the board's end closed): where it can still be written, the
  // pen-up goes out once; the message names the last job line the board certainly completed
  // and its step position then. An unplugged board runs out what it holds; the journal's
  // certain count is that line, and --resume reads the board's QS to skip what ran after.
  bool port_failed(PortStatus s) {
    if (link_lost_) return false;
    link_lost_ = true;
    const std::string why = std::string(port_status_description(s)) + ": " + port_.last_error();
    const std::string up = (checksums_ ? with_ebb_checksum(o_.pen_up) : o_.pen_up) + "\r";
    const bool lifted = port_.write(up, 200) == PortStatus::ok;
    const std::size_t done = std::min(certain_, report_.lines_acked);
    std::string where = "the board had certainly completed job line " + std::to_string(done) +
                        " of " + std::to_string(lines_.size());
    if (done > 0 && o_.line_end_steps.size() >= done)
      where += " (motor steps " + std::to_string(o_.line_end_steps[done - 1][0]) + "," +
               std::to_string(o_.line_end_steps[done - 1][1]) + ")";
    return stop(
        s == PortStatus::disconnected ? StreamStatus::disconnected : StreamStatus::port_error,
        why + "; " + where + "; " +
            (lifted ? "the pen-up was sent"
                    : "the pen could not be lifted: it stays as the board's last move left it") +
            "; reconnect, then --resume continues from where the board stands");
  }

  bool rejected(const Sent& s, const std::string& reply) {
    if (s.kind == Sent::Kind::job) {
      report_.failed_line = long(s.index);
      report_.failed_text = lines_[s.index].text;
    }
    const std::string what = s.kind == Sent::Kind::job
                                 ? "the board rejected job line " + std::to_string(s.index + 1) +
                                       " (" + lines_[s.index].text + "): " + reply
                                 : "the board rejected " + s.name + ": " + reply;
    if (halt(o_.stall_ms)) certain_from_steps();
    if (s.kind == Sent::Kind::job) certain_ = std::min(certain_, s.index);
    return stop(StreamStatus::device_error, what + "; " + stopped_after());
  }

  // After a silence in the future syntax: a board that answers a bare V (no checksum) in the
  // legacy form has rebooted; a live one answers "V,..." or refuses it ("V,!9 Err: ...").
  bool rebooted() {
    std::string version, why;
    bool legacy = false;
    const PortStatus s = ebb_firmware_version(port_, o_.reply_timeout_ms, &version, &why, &legacy);
    in_.clear();
    return s == PortStatus::ok && legacy;
  }

  bool stalled(const Sent& s) {
    // A lost byte can leave a command without its CR: a CR ends it (the board then answers an
    // error or runs it), and the pen goes up if the board still listens.
    const std::string what =
        "no answer to " + s.name + " within " +
        std::to_string((s.kind == Sent::Kind::sync ? o_.reply_timeout_ms : o_.stall_ms) / 1000.0)
            .substr(0, 4) +
        " s";
    outstanding_.clear();
    write("");
    in_.clear();
    if (future_ && report_.status == StreamStatus::ok && rebooted())
      return board_reset("no answer to " + s.name + ", and V is answered in the legacy syntax");
    if (report_.status == StreamStatus::ok && halt(o_.reply_timeout_ms)) certain_from_steps();
    return stop(StreamStatus::stalled,
                "the board stopped answering: " + what + "; " + stopped_after());
  }

  const EbbOptions& o_;
  EbbBoardState board_;
  std::deque<Sent> outstanding_;
  std::string in_;
  std::size_t window_ = 3;
  std::size_t certain_ = 0;
  bool fw3_ = false, future_ = false, checksums_ = false;
  bool button_ = false, power_ = false, link_lost_ = false;
  int last_status_ = 0;
};

}  // namespace

StreamReport stream_ebb(Port& port, const std::vector<machine::OutputLine>& lines,
                        const EbbOptions& options, const StreamHooks& hooks, EbbBoardState* board) {
  EbbSession session(port, lines, options, hooks);
  return session.run(board);
}

}  // namespace burin::plotter
