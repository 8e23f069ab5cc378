// HP-GL for HP / Roland pen plotters: IN; SPn; VSv; PU/PD in absolute plotter units (40/mm),
// short instructions (PD lists split), PU;SP0; at the end.
#include <cmath>

#include "burin/gcode/machine_map.hpp"
#include "writer_fit.hpp"

namespace burin {
namespace {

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
  void line(std::string text, int mark) {
    flush();
    out_.push_back({std::move(text), mark});
  }
  void pen_up_to(Vec2 scene, int mark) {
    const DevicePoint p = map(scene);
    line("PU" + coords(p) + ";", mark);
    at_ = p;
  }
  void pen_down(int mark) {  // at the current point (a dot if nothing follows)
    flush();
    pd_ = "PD", pd_mark_ = mark;
  }
  void draw_to(Vec2 scene, int mark) {
    const DevicePoint p = map(scene);
    if (p == at_ && pd_ != "PD") return;  // rounds onto the previous point
    if (p == at_) return;
    const std::string c = coords(p);
    if (!pd_.empty() && pd_.size() + c.size() + 2 > kMaxInstruction) flush();
    if (pd_.empty()) pd_ = "PD", pd_mark_ = mark;
    pd_ += (pd_.size() > 2 ? "," : "") + c;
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
  void flush() {
    if (pd_.empty()) return;
    out_.push_back({pd_ + ";", pd_mark_});
    pd_.clear();
  }
  const MachineProfile& m_;
  const PaperProfile& paper_;
  std::vector<OutputLine> out_;
  std::string pd_;  // pending PD instruction
  int pd_mark_ = -1;
  DevicePoint at_{-1 << 30, -1 << 30};
};

}  // namespace

std::vector<OutputLine> write_hpgl(const Plan& plan, const MachineProfile& machine) {
  const PaperProfile paper = paper_that_fits(plan, machine, Dialect::hpgl);
  HpglEmitter h(machine, paper);
  h.line("IN;", -1);
  int pen = -1;
  for (const PenPath& p : plan.paths) {
    if (p.points.empty()) continue;
    if (p.pen != pen) {
      if (pen != -1) h.line("PU;", -1);
      h.line("SP" + std::to_string(p.pen) + ";", -1);
      if (pen == -1) h.line("VS" + std::to_string(machine.hpgl_velocity) + ";", -1);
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
  h.line("PU;SP0;", -1);
  return h.take();
}

}  // namespace burin
