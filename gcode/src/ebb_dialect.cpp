// The EBB dialect's planning part (docs/ebb.md): the pen paths planned on the host into the
// board's LM (or SM) step moves, every line with its meaning; the estimate is the planner's own
// time; the reach is the machine's travel from its home corner.
#include <cmath>

#include "burin/base/number_format.hpp"
#include "burin/gcode/ebb_plan.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/machine_map.hpp"
#include "writer_fit.hpp"
#include "writer_parts.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

namespace ge = gcode::ebb;

ge::EbbLimits ebb_limits(const MachineProfile& m) {
  ge::EbbLimits l;
  l.steps_per_mm = m.ebb_steps_per_mm;
  l.pen_down = {m.draw_feed / 60, m.acceleration};
  l.pen_up = {m.travel_feed / 60, m.ebb_pen_up_acceleration};
  l.junction_deviation = m.junction_deviation;
  l.min_move_s = m.ebb_min_move;
  l.pen_up_ms = int(std::lround(m.pen_up_delay * 1000));
  l.pen_down_ms = int(std::lround(m.pen_down_delay * 1000));
  return l;
}

ge::MoveSyntax syntax_of(const MachineProfile& m) {
  return m.ebb_moves == machine::EbbMoves::sm ? ge::MoveSyntax::sm : ge::MoveSyntax::lm;
}

// EM's step-mode code of a microstepping factor (16x = 1 ... full steps = 5).
int step_mode(int microstepping) {
  int code = 5;
  for (int f = 1; f < microstepping; f *= 2) --code;
  return code;
}

// The board set-up: step mode, the servo's two positions and its slew rates, the pen up.
std::vector<std::string> setup_lines(const MachineProfile& m, const ge::EbbLimits& l) {
  const std::string em = std::to_string(step_mode(m.ebb_microstepping));
  return {"EM," + em + "," + em,
          "SC,4," + std::to_string(m.ebb_servo_up),
          "SC,5," + std::to_string(m.ebb_servo_down),
          "SC,11," + std::to_string(m.ebb_servo_rate_up),
          "SC,12," + std::to_string(m.ebb_servo_rate_down),
          "SP,1," + std::to_string(l.pen_up_ms)};
}

// The pen paths in machine mm, then the travel home (the board's QS origin).
std::vector<ge::PlanPath> machine_paths(const Plan& plan, const MachineProfile& m,
                                        const PaperProfile& paper) {
  std::vector<ge::PlanPath> paths = ge::ebb_paths(plan);
  for (ge::PlanPath& p : paths)
    for (Vec2& q : p.points) q = to_machine(q, m, paper);
  paths.push_back({{m.dialect_part().home(m, paper)}, false, -1});
  return paths;
}

struct Planned {
  std::vector<ge::PlanPath> paths;
  ge::EbbPlan plan;
};

Planned plan_job(const Plan& plan, const MachineProfile& m, const PaperProfile& paper) {
  Planned p;
  p.paths = machine_paths(plan, m, paper);
  const long long home[2] = {0, 0};
  p.plan = ge::plan_ebb_motion(p.paths, ebb_limits(m), syntax_of(m), home);
  return p;
}

class EbbWriter final : public DialectWriter {
 public:
  Dialect dialect() const override { return Dialect::ebb; }

  std::vector<OutputLine> write(const Plan& plan, const MachineProfile& m) const override {
    const PaperProfile paper = paper_that_fits(plan, m, Dialect::ebb);
    const Planned p = plan_job(plan, m, paper);
    const ge::EbbLimits limits = ebb_limits(m);
    const std::vector<std::string> setup = setup_lines(m, limits);
    const long long home[2] = {0, 0};
    const ge::EbbJob job = ge::ebb_job(p.plan, setup, syntax_of(m), home);
    std::vector<OutputLine> out;
    out.reserve(job.lines.size());
    const double spm = m.ebb_steps_per_mm;
    int pen = plan.paths.empty() ? 1 : plan.paths.front().pen;
    for (std::size_t i = 0; i < job.lines.size(); ++i) {
      OutputLine line;
      line.text = job.lines[i];
      line.meaning.known = true;
      const ge::EbbMove* move = i >= setup.size() ? &p.plan.moves[i - setup.size()] : nullptr;
      const int path = move ? move->path : -1;
      if (path >= 0 && std::size_t(path) < plan.paths.size()) {
        line.mark = p.paths[std::size_t(path)].mark;
        pen = plan.paths[std::size_t(path)].pen;
      }
      line.meaning.pen = pen;
      const bool pen_line = move ? move->kind == ge::EbbMove::Kind::pen : i + 1 == setup.size();
      if (pen_line) {
        const bool down = move && move->pen_down;
        line.meaning.pen_action = down ? machine::PenAction::down : machine::PenAction::up;
        line.meaning.dwell_seconds = (down ? limits.pen_down_ms : limits.pen_up_ms) / 1000.0;
      } else if (move) {
        const auto& s = job.end_steps[i];
        line.meaning.moves.push_back(
            {double(s[0] + s[1]) / (2 * spm), double(s[0] - s[1]) / (2 * spm)});
        line.meaning.motion = move->pen_down ? machine::Motion::linear : machine::Motion::rapid;
      }
      out.push_back(std::move(line));
    }
    return out;
  }

  double estimate_seconds(const Plan& plan, const MachineProfile& m) const override {
    const PaperProfile paper = effective_placement(plan.placement, m).paper;
    // The set-up's pen lift, then the planned moves and pen changes.
    return m.pen_up_delay + plan_job(plan, m, paper).plan.seconds;
  }

  WriterStatus check_reach(const machine::MachineBox& ink, const MachineProfile& m,
                           const PaperProfile& paper, std::string* message) const override {
    constexpr double kSlack = 0.5 / 80;  // mm: half a motor step
    const machine::MachineBox travel = m.dialect_part().reach(m, paper);
    const double dx = excess(ink.lo.x, ink.hi.x, travel.lo.x, travel.hi.x),
                 dy = excess(ink.lo.y, ink.hi.y, travel.lo.y, travel.hi.y);
    if (dx <= kSlack && dy <= kSlack) return WriterStatus::ok;
    if (message)
      *message = "the plot exceeds the travel of " + m.name + " (X 0.." +
                 format_fixed(travel.hi.x, 1) + ", Y 0.." + format_fixed(travel.hi.y, 1) +
                 " mm from its home corner) by " + along_text(dx, dy, "X", "Y", kSlack);
    return WriterStatus::outside_travel;
  }
  bool supports_pressure(const MachineProfile&) const override { return false; }
  bool pressure_possible() const override { return false; }
};

}  // namespace

const DialectWriter& ebb_writer() {
  static const EbbWriter writer;
  return writer;
}

}  // namespace burin::gcode
