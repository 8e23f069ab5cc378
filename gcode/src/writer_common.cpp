// Shared by the writers: number formatting, the fit check (paper, margins, then the dialect's
// reach: travel or device window).
#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "burin/base/number_format.hpp"
#include "burin/base/text_table.hpp"
#include "burin/gcode/placement.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/machine_map.hpp"
#include "writer_parts.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

constexpr TextRow<WriterStatus> kStatusTable[] = {
    {WriterStatus::ok, "ok"},
    {WriterStatus::outside_paper, "the plot does not fit on the paper"},
    {WriterStatus::outside_travel, "the plot exceeds the machine's travel"},
    {WriterStatus::outside_device, "the plot exceeds the plotter's hard-clip window"},
    {WriterStatus::wrong_dialect, "the machine profile speaks another dialect"},
    {WriterStatus::line_too_long,
     "a G-code line would exceed GRBL's line buffer (79 characters and the newline)"},
    {WriterStatus::outside_margins, "the plot enters the paper's margins"},
};

BBox plan_bbox(const Plan& plan) {
  BBox b{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
         std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const PenPath& p : plan.paths)
    for (Vec2 v : p.points)
      b.x0 = std::min(b.x0, v.x), b.y0 = std::min(b.y0, v.y), b.x1 = std::max(b.x1, v.x),
      b.y1 = std::max(b.y1, v.y);
  return b;
}

}  // namespace

std::string mm_text(double v) {
  return format_fixed(v, 2) + " mm";
}

double excess(double lo, double hi, double min, double max) {
  return std::max({0.0, min - lo, hi - max});
}

std::string along_text(double ex, double ey, const char* x, const char* y, double slack) {
  return (ex > slack ? mm_text(ex) + " along " + x : "") +
         (ex > slack && ey > slack ? " and " : "") +
         (ey > slack ? mm_text(ey) + " along " + y : "");
}

const char* writer_status_description(WriterStatus status) {
  return text_of(kStatusTable, status, "unknown writer status");
}

WriterStatus check_plan_fits(const Plan& plan, const MachineProfile& machine,
                             std::string* message) {
  const BBox b = plan_bbox(plan);
  if (b.x0 > b.x1) return WriterStatus::ok;  // nothing to draw
  const Placement where = effective_placement(plan.placement, machine);
  const PaperProfile& paper = where.paper;
  const Margins& margin = where.margins;
  constexpr double kSlack = 1e-6;  // mm
  auto refuse = [&](WriterStatus status, std::string text) {
    if (message) *message = text + placement_hint(where, machine);
    return status;
  };
  auto along = [&](double ex, double ey, const char* x, const char* y) {
    return along_text(ex, ey, x, y, kSlack);
  };
  const std::string spans = " (drawing spans x " + mm_text(b.x0) + " .. " + mm_text(b.x1) + ", y " +
                            mm_text(b.y0) + " .. " + mm_text(b.y1) + " on the sheet)";
  double ex = excess(b.x0, b.x1, 0, paper.width), ey = excess(b.y0, b.y1, 0, paper.height);
  if (ex > kSlack || ey > kSlack)
    return refuse(WriterStatus::outside_paper, "the plot exceeds paper " + paper.name + " (" +
                                                   format_fixed(paper.width, 1) + " x " +
                                                   format_fixed(paper.height, 1) + " mm) by " +
                                                   along(ex, ey, "x", "y") + spans);
  ex = excess(b.x0, b.x1, margin.left, paper.width - margin.right);
  ey = excess(b.y0, b.y1, margin.top, paper.height - margin.bottom);
  if (ex > kSlack || ey > kSlack)
    return refuse(WriterStatus::outside_margins,
                  "the plot enters the margins of " + paper.name + " (top, right, bottom, left " +
                      format_fixed(margin.top, 1) + ", " + format_fixed(margin.right, 1) + ", " +
                      format_fixed(margin.bottom, 1) + ", " + format_fixed(margin.left, 1) +
                      " mm) by " + along(ex, ey, "x", "y") + spans);
  // The mapping is axis-aligned, so the bbox corners bound every mapped point.
  const Vec2 m0 = to_machine({b.x0, b.y0}, machine, paper),
             m1 = to_machine({b.x1, b.y1}, machine, paper);
  const double lx = std::min(m0.x, m1.x), hx = std::max(m0.x, m1.x);
  const double ly = std::min(m0.y, m1.y), hy = std::max(m0.y, m1.y);
  const machine::MachineBox ink{{lx, ly}, {hx, hy}};
  std::string reach_message;
  const WriterStatus reach =
      dialect_writer(machine.dialect).check_reach(ink, machine, paper, &reach_message);
  if (reach != WriterStatus::ok) return refuse(reach, reach_message);
  return WriterStatus::ok;
}

}  // namespace burin::gcode
