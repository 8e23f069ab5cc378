// The HP-GL dialect's planning part: HP-GL writer, estimate, the sheet's hard-clip window.
#include <string>

#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "writer_parts.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

class HpglWriter final : public DialectWriter {
 public:
  Dialect dialect() const override { return Dialect::hpgl; }
  std::vector<OutputLine> write(const Plan& plan, const MachineProfile& m) const override {
    return write_hpgl(plan, m);
  }
  double estimate_seconds(const Plan& plan, const MachineProfile& m) const override {
    return trapezoid_seconds(plan, m, m.pen_up_delay, m.pen_down_delay);
  }
  WriterStatus check_reach(const machine::MachineBox& ink, const MachineProfile& m,
                           const PaperProfile& paper, std::string* message) const override {
    const double u = m.dialect_part().units_per_mm();
    const machine::MachineBox window = m.dialect_part().reach(m, paper);
    // Half a plotter unit: the writer rounds to whole units.
    const double dx = excess(ink.lo.x, ink.hi.x, window.lo.x, window.hi.x) / u;
    const double dy = excess(ink.lo.y, ink.hi.y, window.lo.y, window.hi.y) / u;
    if (dx <= 0.5 / u && dy <= 0.5 / u) return WriterStatus::ok;
    if (message)
      *message =
          "the ink leaves the " + m.name + " " + paper.name + " window (hard clip " +
          std::to_string(paper.hpgl_x_min) + ".." + std::to_string(paper.hpgl_x_max) + " x " +
          std::to_string(paper.hpgl_y_min) + ".." + std::to_string(paper.hpgl_y_max) +
          " plotter units) by " +
          along_text(dx > 0.5 / u ? dx : 0, dy > 0.5 / u ? dy : 0, "device X", "device Y", 1e-6);
    return WriterStatus::outside_device;
  }
  bool supports_pressure(const MachineProfile&) const override { return false; }
  bool pressure_possible() const override { return false; }
};

}  // namespace

const DialectWriter& hpgl_writer() {
  static const HpglWriter writer;
  return writer;
}

}  // namespace burin::gcode
