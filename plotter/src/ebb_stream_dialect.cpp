// The EBB dialect's streaming part (docs/ebb.md): the FIFO's back-pressure session of
// ebb_streamer.hpp, told each line's motor step position from the lines' meaning so that a
// stop mid-job names the last move the board completed from its QS, and a resumed session
// continues from where the board actually stands.
#include <algorithm>
#include <cmath>

#include "burin/machine/ebb_moves.hpp"
#include "burin/plotter/ebb_streamer.hpp"
#include "streamer_parts.hpp"

namespace burin::plotter {
namespace {

// An SM resume move (old firmware, no LM) runs at one rate, so it goes at a pace any stepper
// starts and stops at without losing steps.
constexpr double kSmResumeSpeed = 25;  // mm/s
constexpr double kMaxStepHz = 24000;   // the planner's motor step rate ceiling (docs/ebb.md)

std::string pen_up_line(const machine::MachineProfile& m) {
  return "SP,1," + std::to_string(std::lround(m.pen_up_delay * 1000));
}
std::string pen_down_line(const machine::MachineProfile& m) {
  return "SP,0," + std::to_string(std::lround(m.pen_down_delay * 1000));
}

// Per line: the motor step position once it has run (motor 1 = (x + y) x steps/mm, motor
// 2 = (x - y)), whether the pen is down after it, whether it is a pen change.
struct Steps {
  std::vector<std::array<long long, 2>> end;
  std::vector<bool> pen_down, pen_line;
};

Steps line_steps(const std::vector<machine::OutputLine>& lines, const machine::MachineProfile& m) {
  Steps s;
  machine::ReadState state;
  std::array<long long, 2> at{0, 0};
  bool down = false;
  for (const machine::OutputLine& l : lines) {
    const machine::LineMeaning meaning = machine::meaning_of(l, m, state);
    if (!meaning.moves.empty()) {
      const Vec2 q = meaning.moves.back();
      at = {std::llround((q.x + q.y) * m.ebb_steps_per_mm),
            std::llround((q.x - q.y) * m.ebb_steps_per_mm)};
    }
    if (meaning.pen_action == machine::PenAction::down) down = true;
    if (meaning.pen_action == machine::PenAction::up) down = false;
    s.end.push_back(at);
    s.pen_down.push_back(down);
    s.pen_line.push_back(meaning.pen_action != machine::PenAction::none);
  }
  return s;
}

// One constant-rate SM move by (d1, d2) motor steps at `speed` mm/s (25,000 steps/s at most).
std::string sm_move(long long d1, long long d2, double spm, double speed) {
  const double dx = double(d1 + d2) / (2 * spm), dy = double(d1 - d2) / (2 * spm);
  const double ms = std::max({1.0, std::ceil(std::hypot(dx, dy) / speed * 1000),
                              std::ceil(double(std::max(std::llabs(d1), std::llabs(d2))) / 25)});
  return "SM," + std::to_string(static_cast<long long>(ms)) + "," + std::to_string(d1) + "," +
         std::to_string(d2);
}

// A straight move by (d1, d2) motor steps from rest to rest, as the planner moves: with LM, a
// constant-acceleration trapezoid (a triangle when too short to reach the speed) at the pen
// state's limits, capped so neither motor steps faster than kMaxStepHz; old firmware (no LM,
// the profile's ebb_moves = "sm", as for the whole job) one SM move at a safe pace.
std::vector<std::string> straight_move(long long d1, long long d2, bool pen_down,
                                       const machine::MachineProfile& m) {
  const double spm = m.ebb_steps_per_mm;
  double v = pen_down ? m.draw_feed / 60 : m.travel_feed / 60;
  if (m.ebb_moves == machine::EbbMoves::sm)
    return {sm_move(d1, d2, spm, std::min(kSmResumeSpeed, v))};
  const double a = pen_down ? m.acceleration : m.ebb_pen_up_acceleration;
  const double dx = double(d1 + d2) / (2 * spm), dy = double(d1 - d2) / (2 * spm);
  const double length = std::hypot(dx, dy);
  if (length <= 0) return {};
  const double fastest = double(std::max(std::llabs(d1), std::llabs(d2))) / length;  // steps/mm
  v = std::min(v, kMaxStepHz / fastest);
  double ramp = v * v / (2 * a);
  if (2 * ramp > length) ramp = length / 2, v = std::sqrt(a * length);
  // Phase ends along the move (mm) and the speeds there; steps rounded from the start, so
  // the phases add up to (d1, d2) exactly.
  const double at[4] = {0, ramp, length - ramp, length};
  const double speed[4] = {0, v, v, 0};
  std::vector<std::string> out;
  long long done[2] = {0, 0};
  for (int k = 1; k < 4; ++k) {
    const double f = at[k] / length;
    const long long to[2] = {k == 3 ? d1 : std::llround(double(d1) * f),
                             k == 3 ? d2 : std::llround(double(d2) * f)};
    const long long ds[2] = {to[0] - done[0], to[1] - done[1]};
    const double seconds = 2 * (at[k] - at[k - 1]) / (speed[k - 1] + speed[k]);
    if (ds[0] == 0 && ds[1] == 0) continue;
    out.push_back(machine::ebb_lm_text(machine::ebb_lm(ds, seconds, speed[k - 1], speed[k])));
    done[0] = to[0], done[1] = to[1];
  }
  return out;
}

// What a resumed session sends before job line *first, from the board's QS: the pen up; if
// the board stopped inside line *first (on its segment, strictly between its ends), that
// line's rest from there (pen down first if it draws) and the job goes on after it; else a
// move from the board to where line *first starts and the pen down if that line draws.
std::vector<std::string> resume_from(const Steps& st, std::size_t* first, const long long board[2],
                                     const machine::MachineProfile& m) {
  std::vector<std::string> out{pen_up_line(m)};
  // The board may have run further than the journal is sure of (an unplugged board finishes
  // what it had taken): it runs in order, so the first line from *first on that ends where it
  // stands (and the motionless pen lines after it) is done.
  // Only as far as it can have been ahead of the journal: the polls that move the certain
  // count come every 64 lines, and the board holds at most its FIFO (32) and two more. A
  // board at 0,0 beyond that (reset, carriage homed by hand) has not run to the job's end.
  constexpr std::size_t kMaxAhead = 64 + 32 + 3;
  for (std::size_t k = *first; k < std::min(st.end.size(), *first + kMaxAhead); ++k)
    if (k > 0 && st.end[k] != st.end[k - 1] && st.end[k][0] == board[0] &&
        st.end[k][1] == board[1]) {
      std::size_t done = k + 1;
      while (done < st.end.size() && st.pen_line[done] && st.end[done] == st.end[k]) ++done;
      *first = done;
      break;
    }
  const std::size_t f = *first;
  if (f >= st.end.size()) return out;
  const std::array<long long, 2> begin = f == 0 ? std::array<long long, 2>{0, 0} : st.end[f - 1];
  const std::array<long long, 2> end = st.end[f];
  const bool draws = f > 0 && st.pen_down[f - 1] && !st.pen_line[f];
  const double ax = double(end[0] - begin[0]), ay = double(end[1] - begin[1]);
  const double bx = double(board[0] - begin[0]), by = double(board[1] - begin[1]);
  const double len2 = ax * ax + ay * ay;
  const double along = len2 > 0 ? (ax * bx + ay * by) / len2 : 0;
  const double off = len2 > 0 ? std::fabs(ax * by - ay * bx) / std::sqrt(len2) : 1e9;
  auto append = [&out](std::vector<std::string> v) { out.insert(out.end(), v.begin(), v.end()); };
  if (len2 > 0 && off <= 1.0 && along > 0 && along < 1) {
    if (draws) out.push_back(pen_down_line(m));
    append(straight_move(end[0] - board[0], end[1] - board[1], draws, m));
    *first = f + 1;
    return out;
  }
  append(straight_move(begin[0] - board[0], begin[1] - board[1], false, m));
  if (draws) out.push_back(pen_down_line(m));
  return out;
}

class EbbStreamer final : public DialectStreamer {
 public:
  machine::Dialect dialect() const override { return machine::Dialect::ebb; }
  StreamReport stream(Port& port, const std::vector<machine::OutputLine>& lines,
                      const machine::MachineProfile& m, const StreamSettings& s,
                      const StreamHooks& hooks) const override {
    EbbOptions o;
    o.fifo_depth = m.ebb_fifo_depth;
    if (s.stall_ms > 0) o.stall_ms = s.stall_ms;
    o.pen_up = pen_up_line(m);
    const Steps steps = line_steps(lines, m);
    o.line_end_steps = steps.end;
    o.first_line = s.first_line;
    if (s.first_line > 0)
      o.resume_from = [&](const long long board[2], std::size_t* first) {
        // A board that counts 0,0 where the job had not been there rebooted or was
        // power-cycled since: its count starts where the carriage stood, which the user is
        // asked to make the home corner (docs/ebb.md, "Reset").
        const std::size_t f = std::min(*first, steps.end.size());
        if (board[0] == 0 && board[1] == 0 && f > 0 &&
            (steps.end[f - 1][0] != 0 || steps.end[f - 1][1] != 0) && hooks.on_log)
          hooks.on_log(
              "the board counts 0,0 steps (it was reset or power-cycled): resuming "
              "with the carriage at its home corner");
        return resume_from(steps, first, board, m);
      };
    return stream_ebb(port, lines, o, hooks);
  }
  // The board's firmware (V) picks the move syntax: LM from 2.7.0, SM before.
  bool for_device(Port& port, machine::MachineProfile& m, std::string* note) const override {
    std::string version, why;
    if (ebb_firmware_version(port, 3000, &version, &why) != PortStatus::ok) return false;
    const machine::EbbMoves moves = machine::ebb_moves_of_firmware(version);
    m.ebb_firmware = version;
    if (moves == m.ebb_moves) return false;
    m.ebb_moves = moves;
    if (note)
      *note =
          "the board's firmware " + version +
          (moves == machine::EbbMoves::sm ? " has no LM moves (2.7.0+): the job goes as SM moves"
                                          : " has LM moves: the job goes as LM moves");
    return true;
  }
  std::size_t resume_line(const std::vector<machine::OutputLine>&,
                          std::size_t certain) const override {
    return certain;
  }
  // Without the board's word: as if it stood where line `first` starts (a pause leaves it
  // there). A session asks the board (its QS) instead.
  std::vector<std::string> resume_preamble(const std::vector<machine::OutputLine>& lines,
                                           std::size_t first,
                                           const machine::MachineProfile& m) const override {
    const Steps steps = line_steps(lines, m);
    const long long at[2] = {first > 0 && first <= lines.size() ? steps.end[first - 1][0] : 0,
                             first > 0 && first <= lines.size() ? steps.end[first - 1][1] : 0};
    return resume_from(steps, &first, at, m);
  }
};

}  // namespace

EbbResumeLines ebb_resume_lines(const std::vector<machine::OutputLine>& job, std::size_t first,
                                const long long board[2], const machine::MachineProfile& m) {
  EbbResumeLines r;
  r.first = first;
  r.lines = resume_from(line_steps(job, m), &r.first, board, m);
  return r;
}

const DialectStreamer& ebb_streamer() {
  static const EbbStreamer streamer;
  return streamer;
}

}  // namespace burin::plotter
