// GRBL G-code: G21 G90 header, servo (M3 S / M5 + G4 P) or Z-axis pen, modal words written
// only when they change, compact numbers, every line fits GRBL's line buffer.
#include <cstdlib>
#include <stdexcept>

#include "burin/base/number_format.hpp"
#include "burin/core/wire.hpp"
#include "burin/machine/grbl_codes.hpp"
#include "burin/machine/machine_map.hpp"
#include "writer_fit.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

using machine::LineMeaning;
using machine::Motion;
using machine::PenAction;

static_assert(wire::kGcodeMaxLine == std::size_t(machine::kGrblMaxLineChars),
              "the firmware's G-code line limit is GRBL's, as the host writer's is");

class GcodeEmitter {
 public:
  GcodeEmitter(const MachineProfile& m, const PaperProfile& paper) : m_(m), paper_(paper) {}

  // A line and what it does; every line runs with the current pen in the holder.
  void line(std::string text, int mark, LineMeaning meaning = {}) {
    if (text.size() > std::size_t(machine::kGrblMaxLineChars))
      throw std::runtime_error(std::string(writer_status_description(WriterStatus::line_too_long)) +
                               ": " + text);
    meaning.known = true;
    meaning.pen = pen_;
    out_.push_back({std::move(text), mark, std::move(meaning)});
  }
  // The operator puts pen `pen` in the holder at the next M0 (or before the job).
  void set_pen(int pen) { pen_ = pen; }
  // A move with only the words that changed; nothing at all when nothing changes.
  void move(int mode, const Vec2* scene, const double* z, double feed, int mark,
            PenAction action = PenAction::none) {
    std::string words;
    LineMeaning meaning;
    if (scene) {
      const Vec2 p = to_machine(*scene, m_, paper_);
      const bool moved_x = word(words, 'X', p.x, x_);  // both words written, X first
      const bool moved_y = word(words, 'Y', p.y, y_);
      const bool moved = moved_x || moved_y;
      // Where the device goes: the numbers as written (an unchanged word left out).
      if (moved) meaning.moves.push_back({device_value(x_), device_value(y_)});
    }
    if (z && word(words, 'Z', *z, z_)) meaning.has_z = true, meaning.z = device_value(z_);
    if (words.empty()) return;
    // Built whole rather than assigned into an empty string: GCC 12 at -O3 reports the
    // assignment's small-string copy as maybe-uninitialized.
    std::string text =
        (mode == motion_ ? std::string() : std::string(mode == 0 ? "G0" : "G1")) + words;
    motion_ = mode;
    meaning.motion = mode == 0 ? Motion::rapid : Motion::linear;
    if (mode == 1) {
      const std::string f = format_fixed(feed, 0);
      if (f != feed_) text += " F" + f, feed_ = f, meaning.feed = device_value(f);
    }
    if (text.front() == ' ') text.erase(0, 1);
    meaning.pen_action = action;
    line(text, mark, std::move(meaning));
  }
  void pen_up(int mark) {
    if (m_.pen_lift == PenLift::z_axis) {
      move(0, nullptr, &m_.z_up, 0, mark, PenAction::up);
    } else {
      line(m_.servo_up == 0 ? "M5" : "M3 S" + std::to_string(m_.servo_up), mark,
           pen_meaning(PenAction::up));
    }
    dwell(m_.pen_up_delay, mark);
  }
  void pen_down(double z, int mark) {
    if (m_.pen_lift == PenLift::z_axis)
      move(1, nullptr, &z, m_.z_feed, mark, PenAction::down);
    else
      line("M3 S" + std::to_string(m_.servo_down), mark, pen_meaning(PenAction::down));
    dwell(m_.pen_down_delay, mark);
  }
  // M0: GRBL stops the program (synchronised) until cycle start; the operator changes pens.
  void program_pause(int mark) {
    LineMeaning meaning;
    meaning.pause = meaning.synchronises = true;
    meaning.pen_action = PenAction::select;
    line("M0", mark, std::move(meaning));
  }
  void travel(Vec2 scene, int mark) {
    move(m_.rapid_travel ? 0 : 1, &scene, nullptr, m_.travel_feed, mark);
  }
  void home(int mark) {  // machine zero
    const Vec2 h = to_scene({0, 0}, m_, paper_);
    move(m_.rapid_travel ? 0 : 1, &h, nullptr, m_.travel_feed, mark);
  }
  std::vector<OutputLine> take() { return std::move(out_); }

 private:
  void dwell(double seconds, int mark) {
    if (seconds <= 0) return;
    LineMeaning meaning;
    const std::string p = format_fixed(seconds, 3);
    meaning.synchronises = true;  // G4 waits for the planner to empty before its ok
    meaning.dwell_seconds = device_value(p);
    line("G4 P" + p, mark, std::move(meaning));
  }
  static LineMeaning pen_meaning(PenAction action) {
    LineMeaning meaning;
    meaning.pen_action = action;
    return meaning;
  }
  // The number a word carries, as the device reads it.
  static double device_value(const std::string& written) {
    return std::strtod(written.c_str(), nullptr);
  }
  // Appends the word if its written value changed; true if it did.
  bool word(std::string& words, char letter, double value, std::string& last) {
    const std::string v = format_fixed(value, m_.decimals);
    if (v == last) return false;
    words += ' ';
    words += letter;
    words += v;
    last = v;
    return true;
  }

  const MachineProfile& m_;
  const PaperProfile& paper_;
  std::vector<OutputLine> out_;
  int motion_ = -1;
  int pen_ = 0;
  std::string x_ = "?", y_ = "?", z_ = "?", feed_ = "?";  // "?": unknown after power-up
};

std::string joined(const std::vector<OutputLine>& lines) {
  std::string out;
  for (const OutputLine& l : lines) out += (out.empty() ? "" : "\n") + l.text;
  return out;
}

}  // namespace

GrblFixedLines grbl_fixed_lines(const Plan& plan, const MachineProfile& machine) {
  const PaperProfile paper = paper_that_fits(plan, machine, Dialect::grbl);
  GrblFixedLines out;
  {
    GcodeEmitter g(machine, paper);
    g.line("G21", -1);
    g.line("G90", -1);
    g.pen_up(-1);
    out.start = joined(g.take());
  }
  {
    GcodeEmitter g(machine, paper);
    g.pen_down(machine.z_down, -1);
    out.pen_down = joined(g.take());
  }
  {
    GcodeEmitter g(machine, paper);
    g.pen_up(-1);
    out.pen_up = joined(g.take());
  }
  {
    GcodeEmitter g(machine, paper);
    g.home(-1);
    out.end = joined(g.take());
  }
  return out;
}

std::vector<OutputLine> write_gcode(const Plan& plan, const MachineProfile& machine) {
  const PaperProfile paper = paper_that_fits(plan, machine, Dialect::grbl);
  GcodeEmitter g(machine, paper);
  for (const PenPath& p : plan.paths)
    if (!p.points.empty()) {
      g.set_pen(p.pen);  // the pen the operator puts in before the job
      break;
    }
  g.line("; burin: " + machine.name + ", paper " + paper.name + ", " +
             std::to_string(plan.paths.size()) + " pen paths",
         -1);
  g.line("G21", -1);
  g.line("G90", -1);
  g.pen_up(-1);
  int pen = -1;
  const bool several_pens = !plan.paths.empty() && plan.paths.front().pen != plan.paths.back().pen;
  for (std::size_t i = 0; i < plan.paths.size(); ++i) {
    const PenPath& p = plan.paths[i];
    if (p.points.empty()) continue;
    if (p.pen != pen) {
      if (pen != -1) {
        g.home(-1);
        g.line("; change to pen " + std::to_string(p.pen) + " (" + machine.pen(p.pen).name +
                   "), then resume",
               -1);
        g.set_pen(p.pen);
        g.program_pause(-1);
      } else if (several_pens) {
        g.line("; pen " + std::to_string(p.pen) + " (" + machine.pen(p.pen).name + ")", -1);
      }
      pen = p.pen;
    }
    const bool pressure = p.z.size() == p.points.size();
    const double z0 = pressure ? p.z[0] : machine.z_down;
    if (p.joined) {
      g.move(1, &p.points[0], pressure ? &p.z[0] : nullptr, machine.draw_feed, p.mark);
    } else {
      g.travel(p.points[0], p.mark);
      g.pen_down(z0, p.mark);
    }
    for (std::size_t k = 1; k < p.points.size(); ++k)
      g.move(1, &p.points[k], pressure ? &p.z[k] : nullptr, machine.draw_feed, p.mark);
    const PenPath* next = i + 1 < plan.paths.size() ? &plan.paths[i + 1] : nullptr;
    if (next && next->joined && next->pen == p.pen) continue;
    // A lift between two pieces of one mark belongs to that mark (its lines stay contiguous).
    g.pen_up(next && next->mark == p.mark ? p.mark : -1);
  }
  g.home(-1);
  return g.take();
}

}  // namespace burin::gcode
