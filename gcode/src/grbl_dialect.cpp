// The GRBL dialect's planning part: G-code writer, estimate with Z-axis lifts, machine travel.
#include <cmath>

#include "burin/base/number_format.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "writer_parts.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

class GrblWriter final : public DialectWriter {
 public:
  Dialect dialect() const override { return Dialect::grbl; }
  std::vector<OutputLine> write(const Plan& plan, const MachineProfile& m) const override {
    return write_gcode(plan, m);
  }
  double estimate_seconds(const Plan& plan, const MachineProfile& m) const override {
    // A Z-axis pen travels between z_up and z_down at z_feed on top of the settling dwell.
    const double z =
        m.pen_lift == PenLift::z_axis ? std::abs(m.z_up - m.z_down) / (m.z_feed / 60) : 0;
    return trapezoid_seconds(plan, m, m.pen_up_delay + z, m.pen_down_delay + z);
  }
  WriterStatus check_reach(const machine::MachineBox& ink, const MachineProfile& m,
                           const PaperProfile& paper, std::string* message) const override {
    constexpr double kSlack = 1e-6;  // mm
    const machine::MachineBox travel = m.dialect_part().reach(m, paper);
    const double dx = excess(ink.lo.x, ink.hi.x, travel.lo.x, travel.hi.x),
                 dy = excess(ink.lo.y, ink.hi.y, travel.lo.y, travel.hi.y);
    if (dx <= kSlack && dy <= kSlack) return WriterStatus::ok;
    if (message)
      *message = "the plot exceeds the travel of " + m.name + " (X " +
                 format_fixed(travel.lo.x, 1) + ".." + format_fixed(travel.hi.x, 1) + ", Y " +
                 format_fixed(travel.lo.y, 1) + ".." + format_fixed(travel.hi.y, 1) + " mm) by " +
                 along_text(dx, dy, "X", "Y", kSlack);
    return WriterStatus::outside_travel;
  }
  bool supports_pressure(const MachineProfile& m) const override {
    return m.pen_lift == PenLift::z_axis;
  }
  bool pressure_possible() const override { return true; }
};

}  // namespace

const DialectWriter& grbl_writer() {
  static const GrblWriter writer;
  return writer;
}

}  // namespace burin::gcode
