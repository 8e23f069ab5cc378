#include "burin/plotter/hpgl_streamer.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <deque>

#include "burin/machine/hpgl_codes.hpp"
#include "elapsed.hpp"
#include "reply_reader.hpp"
#include "session_base.hpp"

namespace burin::plotter {

namespace {

using detail::Clock;
using detail::ms_since;

constexpr int kWriteSliceMs = 200;    // a write waits for XON in slices, checking the controls
constexpr int kSpacePollPauseMs = 5;  // between ESC.B polls while the buffer is full

// A job line followed by "OA;" is a checkpoint: the plotter answers OA (its position) only when
// it reaches the instruction, after executing every one before it. ESC.B says only that bytes
// left the buffer (a plotter that lost them, or hung up, still answers it), so lines count as
// certainly executed from OA answers alone, and a job is complete only when the OA after its
// last line was answered.
constexpr std::size_t kCheckpointLines = 16;  // job lines between checkpoints, at most about

struct Outgoing {
  std::string bytes;  // text (+ "OA;" at a checkpoint) + '\n'
  long job_index = -1;
  bool checkpoint = false;
};

bool is_position_answer(const std::string& line) {  // OA: "x,y,pen"; ESC.B/ESC.E: one number
  return std::count(line.begin(), line.end(), ',') == 2;
}

// A reply no HP-GL plotter gives, said so that the user knows what is on the port.
std::string unexpected_reply(const std::string& line, const std::string& context) {
  const std::string shown = "\"" + detail::printable(line) + "\"";
  for (const char* grbl : {"ok", "error:", "ALARM:", "Grbl ", "<Idle", "<Run", "<Alarm", "[MSG:"})
    if (line.rfind(grbl, 0) == 0)
      return "the device answers " + shown + " like a GRBL controller, not an HP-GL plotter: " +
             "choose its machine profile (--machine generic-grbl-servo, or its .toml)";
  return "unrecognised reply " + shown + context;
}

class HpglSession : detail::SessionBase {
 public:
  HpglSession(Port& port, const std::vector<machine::OutputLine>& lines, const HpglOptions& options,
              const StreamHooks& hooks)
      : SessionBase(port, lines, options.first_line, hooks), opt_(options), reader_(port) {}

  StreamReport run() {
    const auto start = Clock::now();
    build_queue();
    if (connect() && send_setup() && send_job()) finish();
    report_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    report_.rx_buffer = static_cast<std::size_t>(total_space_ > 0 ? total_space_ : 0);
    return report_;
  }

 private:
  void build_queue() {
    for (const std::string& p : opt_.preamble) queue_.push_back({p + "\n", -1});
    setup_end_ = queue_.size();
    bool in_setup = opt_.preamble.empty();
    std::size_t since_checkpoint = 0;
    for (std::size_t i = opt_.first_line; i < lines_.size(); ++i) {
      if (in_setup && lines_[i].mark >= 0) in_setup = false;
      const std::string& text = lines_[i].text;
      // At the end of a mark (resume restarts at a mark), and after the last line.
      const bool last = i + 1 == lines_.size();
      const bool checkpoint =
          last || (++since_checkpoint >= kCheckpointLines && lines_[i + 1].mark != lines_[i].mark);
      if (checkpoint) since_checkpoint = 0;
      const char* sep = !text.empty() && text.back() == ';' ? "" : ";";
      queue_.push_back({text + (checkpoint ? sep + std::string("OA;") : "") + "\n",
                        static_cast<long>(i), checkpoint});
      if (in_setup) setup_end_ = queue_.size();
    }
  }

  // An OA answer: the oldest checkpoint not yet answered has been executed, with all before it.
  bool confirmed(const std::string& answer) {
    if (unconfirmed_.empty())
      return stop(StreamStatus::garbled_reply,
                  "a position answer \"" + detail::printable(answer) + "\" that nothing asked for");
    const std::size_t certain = static_cast<std::size_t>(unconfirmed_.front()) + 1;
    unconfirmed_.pop_front();
    report_.lines_certain = std::max(report_.lines_certain, certain);
    report_.lines_acked = std::max(report_.lines_acked, certain);
    if (hooks_.on_progress) hooks_.on_progress(report_.lines_acked, report_.lines_certain);
    return true;
  }

  // Takes the OA answers that have arrived; the next other line is returned (ok), or timeout.
  PortStatus next_answer(int timeout_ms, std::string* line) {
    for (;;) {
      const PortStatus r = reader_.next_line(timeout_ms, line);
      if (r != PortStatus::ok || !is_position_answer(*line)) return r;
      if (!confirmed(*line)) return PortStatus::io_error;
    }
  }

  bool take_confirmations() {
    std::string line;
    while (reader_.has_line()) {
      line = reader_.pop_line();
      if (!is_position_answer(line))
        return stop(StreamStatus::garbled_reply, unexpected_reply(line, " from the plotter"));
      if (!confirmed(line)) return false;
    }
    return true;
  }

  // Device control instruction with a numeric reply ("<n>\r"). false on failure (report set).
  // connecting: the plotter's buffer was just emptied, nothing can hold the answer back.
  bool query(const char* instruction, long* value, bool connecting = false) {
    const std::size_t written_before = written_;
    // Behind an XOFF the query waits in the line until the plotter has room again.
    const bool polling = connecting || opt_.flow == HpglFlow::esc_b_polling;
    const int timeout = polling ? opt_.reply_timeout_ms : opt_.xoff_reply_timeout_ms;
    const PortStatus w = port_.write(instruction, timeout);
    if (w == PortStatus::timeout) return held_off(timeout);
    if (w != PortStatus::ok) return port_failed(w);
    std::string line;
    const PortStatus r = next_answer(timeout, &line);
    if (r == PortStatus::io_error && report_.status != StreamStatus::ok) return false;
    // Behind an XOFF (or CTS low) the query itself is still in our output queue: silence then
    // means the plotter stopped consuming, which is the stall bound's case, not a dead link.
    if (r == PortStatus::timeout && !polling) return held_off(timeout);
    if (r == PortStatus::timeout)
      return stop(StreamStatus::no_response, std::string("no answer to ESC") + (instruction + 1) +
                                                 " within " + std::to_string(timeout) +
                                                 " ms: the link is dead");
    if (r != PortStatus::ok) return port_failed(r);
    char* end = nullptr;
    *value = std::strtol(line.c_str(), &end, 10);
    if (end == line.c_str() || *end != '\0')
      return stop(StreamStatus::garbled_reply,
                  unexpected_reply(line, std::string(" to ESC") + (instruction + 1)));
    last_query_written_ = written_before;
    return true;
  }

  // ESC.B: free buffer space. Everything written before the query has reached the device, so
  // what it has consumed is what we wrote then minus what still sits in its buffer.
  bool query_space(long* free_bytes, bool connecting = false) {
    if (!query("\x1b.B", free_bytes, connecting)) return false;
    if (*free_bytes != last_free_ || last_change_ == Clock::time_point{})
      last_change_ = Clock::now();
    last_free_ = *free_bytes;
    if (total_space_ > 0) {
      const long used = std::max(0L, total_space_ - *free_bytes);
      const long consumed = static_cast<long>(last_query_written_) - used;
      account(consumed > 0 ? static_cast<std::size_t>(consumed) : 0);
    }
    return true;
  }

  bool check_errors(const std::string& when) {
    long code = 0;
    if (!query("\x1b.E", &code)) return false;
    if (code == 0) return true;
    report_.device_code = static_cast<int>(code);
    constexpr long kOverflow = static_cast<long>(machine::HpglError::buffer_overflow);
    return stop(StreamStatus::device_error,
                "the plotter reports error " + std::to_string(code) + " (" +
                    hpgl_io_error_description(static_cast<int>(code)) + ") " + when +
                    (code == kOverflow ? ": its handshake did not stop us; set the plotter and "
                                         "--flow to the same handshake, or use --flow esc-b"
                                       : ""));
  }

  // Lines whose bytes the device has consumed count as acknowledged (not as executed: only an
  // OA answer proves that).
  void account(std::size_t consumed_bytes) {
    std::size_t acked = report_.lines_acked, offset = 0;
    long last_job_index = -1;
    for (const Outgoing& o : queue_) {
      offset += o.bytes.size();
      if (offset > consumed_bytes) break;
      if (o.job_index >= 0) last_job_index = o.job_index;
    }
    if (last_job_index >= 0) acked = std::max(acked, static_cast<std::size_t>(last_job_index) + 1);
    if (acked == report_.lines_acked) return;
    report_.lines_acked = acked;
    if (hooks_.on_progress) hooks_.on_progress(acked, report_.lines_certain);
  }

  bool connect() {
    port_.flush();
    long free_bytes = 0;
    if (query_space(&free_bytes, true)) {
      total_space_ = free_bytes;
      log("plotter buffer: " + std::to_string(free_bytes) + " bytes free");
      return true;
    }
    if (report_.status != StreamStatus::no_response) return false;  // hang-up, garbage
    if (!probe_other_device()) return false;
    if (opt_.flow == HpglFlow::esc_b_polling) {
      report_.status = StreamStatus::connect_failed;
      report_.message = "ESC.B polling needs a plotter that answers ESC.B: " + report_.message;
      return false;
    }
    log("no answer to ESC.B: streaming on port flow control alone, without progress queries");
    report_.status = StreamStatus::ok;
    report_.message.clear();
    accounting_ = false;
    return true;
  }

  // No answer to ESC.B. A GRBL controller (a wrong --machine) keeps quiet until a newline; an
  // empty HP-GL instruction ";" and a newline make it answer "ok", and mean nothing to HP-GL.
  bool probe_other_device() {
    const PortStatus w = port_.write(";\n", opt_.reply_timeout_ms);
    if (w != PortStatus::ok && w != PortStatus::timeout) return port_failed(w);
    std::string line;
    const PortStatus r = reader_.next_line(opt_.reply_timeout_ms, &line);
    if (r == PortStatus::timeout) return true;
    if (r != PortStatus::ok) return port_failed(r);
    return stop(StreamStatus::connect_failed, unexpected_reply(line, " to ESC.B"));
  }

  // The plotter answers ESC.B but its buffer has not moved for the stall bound: it is stuck
  // on an instruction that never ends (a lost byte took its terminator) or has stopped.
  bool stalled() {
    const long still_ms = ms_since(last_change_);
    if (last_free_ >= total_space_ || still_ms <= opt_.stall_ms) return false;
    // The plotter's own diagnosis first: an overflow (error 16) explains the stall.
    if (!check_errors("while its buffer stopped draining")) return true;
    return !stop(StreamStatus::stalled,
                 "the plotter's buffer has held " + std::to_string(total_space_ - last_free_) +
                     " bytes without consuming any for " + std::to_string(still_ms) + " ms (" +
                     std::to_string(report_.lines_total - report_.lines_acked) +
                     " lines not consumed): bytes were probably lost on the link and an "
                     "instruction waits for its terminator");
  }

  bool wait_until_empty(int timeout_ms) {
    if (!accounting_) return true;
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      long free_bytes = 0;
      if (!query_space(&free_bytes)) return false;
      if (free_bytes >= total_space_) return true;
      if (stalled()) return abandon();
      if (Clock::now() > deadline)
        return stop(StreamStatus::no_response, "the plotter's buffer did not drain within " +
                                                   std::to_string(timeout_ms) + " ms");
      if (!poll_controls()) return false;
      reader_.pump(std::min(50, opt_.query_period_ms));  // pause between polls
    }
  }

  // Our output has been stopped by the plotter's handshake (XOFF / CTS low) for `ms`.
  bool held_off(int ms) {
    stop(StreamStatus::stalled, "the plotter has held our output (XOFF / CTS low) for " +
                                    std::to_string(ms) + " ms with " +
                                    std::to_string(report_.lines_total - report_.lines_acked) +
                                    " lines not consumed: it stopped consuming the job");
    return abandon();
  }

  // A stalled plotter: discard what it holds and lift the pen, as an abort does.
  bool abandon() {
    port_.flush();
    port_.write("\x1b.K", 1000);
    port_.write("PU;\n", 1000);
    report_.message += "; plotter buffer discarded (ESC.K), pen lifted";
    return false;
  }

  bool send_setup() {
    for (std::size_t i = 0; i < setup_end_; ++i)
      if (!send(i)) return false;
    next_ = setup_end_;
    return wait_until_empty(opt_.reply_timeout_ms * 4) && check_errors("after the setup lines");
  }

  bool send(std::size_t index) {
    const Outgoing& o = queue_[index];
    // Polling keeps a margin free. With port flow control the device stops us itself, but
    // bytes in flight are still capped at its buffer size: a pty (or a UART's 4 KB kernel
    // buffer) queues whatever we write ahead of our ESC.B, and its answer would come late.
    if (opt_.flow == HpglFlow::esc_b_polling || accounting_) {
      // Port flow control: up to one buffer more than fits, so the plotter's XOFF does the
      // fine control and the queue ahead of a query stays one buffer long.
      const long margin = opt_.flow == HpglFlow::esc_b_polling ? opt_.margin_bytes : -total_space_;
      const long need = static_cast<long>(o.bytes.size()) + margin;
      while (last_free_ - static_cast<long>(written_ - last_query_written_) < need) {
        long free_bytes = 0;
        if (!query_space(&free_bytes)) return false;
        if (free_bytes >= need) continue;
        if (stalled()) return abandon();
        if (!poll_controls()) return false;
        // Polling: give the plotter a moment. With a handshake the next query's answer waits
        // for the plotter anyway (it queues behind what we wrote).
        if (opt_.flow == HpglFlow::esc_b_polling) reader_.pump(kSpacePollPauseMs);
      }
    }
    // With XON/XOFF or RTS/CTS a write can wait a long time (the plotter is drawing): wait in
    // slices so pause and abort stay responsive; a hang-up ends the wait at once.
    std::size_t done = 0;
    auto blocked_since = Clock::now();
    while (done < o.bytes.size()) {
      const PortStatus w = port_.write(std::string_view(o.bytes).substr(done, 1), kWriteSliceMs);
      if (w == PortStatus::ok) {
        if (++done == o.bytes.size() && o.checkpoint) unconfirmed_.push_back(o.job_index);
        ++written_;
        if (o.job_index >= 0) ++report_.bytes_sent;
        blocked_since = Clock::now();
        continue;
      }
      if (w != PortStatus::timeout) return port_failed(w);
      if (ms_since(blocked_since) > opt_.xoff_reply_timeout_ms)
        return held_off(opt_.xoff_reply_timeout_ms);
      if (!poll_controls()) return false;
    }
    return true;
  }

  bool send_job() {
    auto last_query = Clock::now();
    for (; next_ < queue_.size(); ++next_) {
      if (!poll_controls() || !send(next_)) return false;
      if (ms_since(last_query) >= opt_.query_period_ms) {
        last_query = Clock::now();
        long free_bytes = 0;
        if (accounting_ && !query_space(&free_bytes)) return false;
        // Without queries nothing else reads the OA answers (or a wrong device's replies).
        if (!accounting_) {
          reader_.pump(0);
          if (!take_confirmations()) return false;
        }
        const long at = queue_[next_].job_index;
        if (accounting_ && !check_errors("by line " + std::to_string(at + 1))) return false;
      }
    }
    return true;
  }

  void finish() {
    if (!wait_until_empty(opt_.completion_timeout_ms)) return;
    if (accounting_ && !check_errors("at the end of the job")) return;
    wait_for_confirmation();
  }

  // The buffer is empty (or cannot be asked): the OA after the last line is answered once the
  // plotter has drawn everything before it. No answer: the job is not known to be drawn.
  void wait_for_confirmation() {
    const auto deadline = Clock::now() + std::chrono::milliseconds(opt_.confirm_timeout_ms);
    while (!unconfirmed_.empty()) {
      if (!take_confirmations()) return;
      if (unconfirmed_.empty()) break;
      if (Clock::now() > deadline) {
        stop(StreamStatus::unconfirmed,
             "the plotter did not answer the OA instruction sent after the last line within " +
                 std::to_string(opt_.confirm_timeout_ms) +
                 " ms: " + std::to_string(report_.lines_total - report_.lines_certain) +
                 " lines are not known to be drawn (the link lost them, or the plotter hung up)");
        return;
      }
      if (!poll_controls()) return;
      const PortStatus s = reader_.pump(50);
      if (s != PortStatus::ok && s != PortStatus::timeout) {
        port_failed(s);
        return;
      }
    }
    if (report_.lines_certain < lines_.size()) {  // cannot happen: the last line confirms
      stop(StreamStatus::unconfirmed, "the end of the job was not confirmed");
      return;
    }
    report_.lines_acked = lines_.size();
    if (hooks_.on_progress) hooks_.on_progress(lines_.size(), lines_.size());
  }

  // Pause: stop sending (HPGL has no feed hold; the plotter finishes what it holds).
  // Abort: ESC.K discards the plotter's buffer, then the pen goes up.
  bool poll_controls() {
    if (!hooks_.poll_control) return true;
    for (;;) {
      const ControlRequest r = hooks_.poll_control();
      if (r == ControlRequest::pause && !paused_) log("paused: no more lines sent");
      if (r == ControlRequest::pause) paused_ = true;
      if (r == ControlRequest::resume) paused_ = false;
      if (r == ControlRequest::toggle) paused_ = !paused_;
      if (r == ControlRequest::abort) {
        stop(StreamStatus::aborted, "job stopped");
        return abandon();
      }
      if (!paused_) return true;
      const PortStatus s = reader_.pump(100);
      if (s != PortStatus::ok && s != PortStatus::timeout) return port_failed(s);
    }
  }

  const HpglOptions& opt_;
  detail::ReplyReader reader_;
  std::vector<Outgoing> queue_;
  std::deque<long> unconfirmed_;  // job indices of checkpoints written, not yet answered
  std::size_t setup_end_ = 0, next_ = 0;
  std::size_t written_ = 0;             // bytes of the queue written so far
  std::size_t last_query_written_ = 0;  // written_ when the last query went out
  long total_space_ = 0;                // device buffer size (ESC.B on an empty buffer)
  long last_free_ = 0;                  // last ESC.B answer
  Clock::time_point last_change_{};     // when an ESC.B answer last differed from the one before
  bool accounting_ = true, paused_ = false;
};

}  // namespace

const char* hpgl_io_error_description(int code) {
  return machine::describe(static_cast<machine::HpglError>(code));
}

StreamReport stream_hpgl(Port& port, const std::vector<machine::OutputLine>& lines,
                         const HpglOptions& options, const StreamHooks& hooks) {
  return HpglSession(port, lines, options, hooks).run();
}

}  // namespace burin::plotter
