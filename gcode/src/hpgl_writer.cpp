// HP-GL for HP / Roland pen plotters: IN; SPn; VSv; PU/PD in absolute plotter units (40/mm),
// short instructions (PD lists split), PU;SP0; at the end.
#include <cmath>

#include "burin/machine/machine_map.hpp"
#include "writer_fit.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

using machine::LineMeaning;
using machine::Motion;
using machine::PenAction;

constexpr std::size_t kMaxInstruction = 72;  // characters; keeps every line short

struct DevicePoint {
  long x = 0, y = 0;
  bool operator==(const DevicePoint&) const = default;
};

class HpglEmitter {
 public:
  HpglEmitter(const MachineProfile& m, const PaperProfile& paper) : m_(m), paper_(paper) {}
  DevicePoint map(Vec2 scene) const {
    const Vec2 d = to_machine(scene, m_, paper_);
    return {std::lround(d.x), std::lround(d.y)};
  }
  void line(std::string text, int mark, LineMeaning meaning = {}) {
    flush();
    meaning.known = true;
    if (meaning.pen_action == PenAction::select) pen_ = meaning.pen;
    meaning.pen = pen_;
    out_.push_back({std::move(text), mark, std::move(meaning)});
  }
  void pen_up_to(Vec2 scene, int mark) {
    const DevicePoint p = map(scene);
    LineMeaning meaning = pen_meaning(PenAction::up);
    meaning.motion = Motion::rapid;
    meaning.moves.push_back(point(p));
    line("PU" + coords(p) + ";", mark, std::move(meaning));
    at_ = p;
  }
  void pen_down(int mark) {  // at the current point (a dot if nothing follows)
    flush();
    pd_ = "PD", pd_mark_ = mark;
  }
  static LineMeaning pen_meaning(PenAction action, int pen = 0) {
    LineMeaning meaning;
    meaning.pen_action = action;
    meaning.pen = pen;
    return meaning;
  }
  void draw_to(Vec2 scene, int mark) {
    const DevicePoint p = map(scene);
    if (p == at_ && pd_ != "PD") return;  // rounds onto the previous point
    if (p == at_) return;
    const std::string c = coords(p);
    if (!pd_.empty() && pd_.size() + c.size() + 2 > kMaxInstruction) flush();
    if (pd_.empty()) pd_ = "PD", pd_mark_ = mark;
    pd_ += (pd_.size() > 2 ? "," : "") + c;
    pd_moves_.push_back(point(p));
    at_ = p;
  }
  std::vector<OutputLine> take() {
    flush();
    return std::move(out_);
  }

 private:
  static std::string coords(DevicePoint p) {
    return std::to_string(p.x) + "," + std::to_string(p.y);
  }
  static Vec2 point(DevicePoint p) { return {double(p.x), double(p.y)}; }
  void flush() {
    if (pd_.empty()) return;
    LineMeaning meaning = pen_meaning(PenAction::down, pen_);
    meaning.known = true;
    if (!pd_moves_.empty()) meaning.motion = Motion::linear;  // "PD;" alone: a dot, no move
    meaning.moves = std::move(pd_moves_);
    out_.push_back({pd_ + ";", pd_mark_, std::move(meaning)});
    pd_.clear();
    pd_moves_.clear();
  }
  const MachineProfile& m_;
  const PaperProfile& paper_;
  std::vector<OutputLine> out_;
  std::string pd_;              // pending PD instruction
  std::vector<Vec2> pd_moves_;  // its points, plotter units
  int pd_mark_ = -1;
  int pen_ = 0;  // selected pen (SP), 0 = none
  DevicePoint at_{-1 << 30, -1 << 30};
};

}  // namespace

std::vector<OutputLine> write_hpgl(const Plan& plan, const MachineProfile& machine) {
  const PaperProfile paper = paper_that_fits(plan, machine, Dialect::hpgl);
  HpglEmitter h(machine, paper);
  h.line("IN;", -1, HpglEmitter::pen_meaning(PenAction::up));  // IN: pen up, no pen
  int pen = -1;
  for (const PenPath& p : plan.paths) {
    if (p.points.empty()) continue;
    if (p.pen != pen) {
      if (pen != -1) h.line("PU;", -1, HpglEmitter::pen_meaning(PenAction::up));
      h.line("SP" + std::to_string(p.pen) + ";", -1,
             HpglEmitter::pen_meaning(PenAction::select, p.pen));
      if (pen == -1) {
        LineMeaning velocity;
        velocity.feed = machine.hpgl_velocity * 600.0;  // VS cm/s -> mm/min
        h.line("VS" + std::to_string(machine.hpgl_velocity) + ";", -1, std::move(velocity));
      }
      pen = p.pen;
    }
    if (p.joined) {
      h.draw_to(p.points[0], p.mark);
    } else {
      h.pen_up_to(p.points[0], p.mark);
      h.pen_down(p.mark);
    }
    for (std::size_t k = 1; k < p.points.size(); ++k) h.draw_to(p.points[k], p.mark);
  }
  h.line("PU;SP0;", -1, HpglEmitter::pen_meaning(PenAction::select, 0));  // pen put away
  return h.take();
}

}  // namespace burin::gcode
