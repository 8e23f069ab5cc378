// Shared by the writers: number formatting, fit checks (paper, travel, device window), saving.
#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "burin/base/atomic_file.hpp"
#include "burin/base/number_format.hpp"
#include "burin/base/text_table.hpp"
#include "burin/gcode/machine_map.hpp"
#include "burin/gcode/placement.hpp"
#include "burin/gcode/writers.hpp"

namespace burin {
namespace {

constexpr TextRow<WriterStatus> kStatusTable[] = {
    {WriterStatus::ok, "ok"},
    {WriterStatus::outside_paper, "the plot does not fit on the paper"},
    {WriterStatus::outside_travel, "the plot exceeds the machine's travel"},
    {WriterStatus::outside_device, "the plot exceeds the plotter's hard-clip window"},
    {WriterStatus::wrong_dialect, "the machine profile speaks another dialect"},
    {WriterStatus::line_too_long, "a G-code line would exceed GRBL's 80-character line buffer"},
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

std::string mm(double v) {
  return format_number(v, 2) + " mm";
}

// How far [lo, hi] sticks out of [min, max]; the larger side, 0 if inside.
double excess(double lo, double hi, double min, double max) {
  return std::max({0.0, min - lo, hi - max});
}

}  // namespace

const char* writer_status_description(WriterStatus status) {
  return text_of(kStatusTable, status, "unknown writer status");
}

std::string format_number(double value, int decimals) {
  return format_fixed(value, decimals);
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
    return (ex > kSlack ? mm(ex) + " along " + x : "") +
           (ex > kSlack && ey > kSlack ? " and " : "") +
           (ey > kSlack ? mm(ey) + " along " + y : "");
  };
  const std::string spans = " (drawing spans x " + mm(b.x0) + " .. " + mm(b.x1) + ", y " +
                            mm(b.y0) + " .. " + mm(b.y1) + " on the sheet)";
  double ex = excess(b.x0, b.x1, 0, paper.width), ey = excess(b.y0, b.y1, 0, paper.height);
  if (ex > kSlack || ey > kSlack)
    return refuse(WriterStatus::outside_paper, "the plot exceeds paper " + paper.name + " (" +
                                                   format_number(paper.width, 1) + " x " +
                                                   format_number(paper.height, 1) + " mm) by " +
                                                   along(ex, ey, "x", "y") + spans);
  ex = excess(b.x0, b.x1, margin.left, paper.width - margin.right);
  ey = excess(b.y0, b.y1, margin.top, paper.height - margin.bottom);
  if (ex > kSlack || ey > kSlack)
    return refuse(WriterStatus::outside_margins,
                  "the plot enters the margins of " + paper.name + " (top, right, bottom, left " +
                      format_number(margin.top, 1) + ", " + format_number(margin.right, 1) + ", " +
                      format_number(margin.bottom, 1) + ", " + format_number(margin.left, 1) +
                      " mm) by " + along(ex, ey, "x", "y") + spans);
  // The mapping is axis-aligned, so the bbox corners bound every mapped point.
  const Vec2 m0 = to_machine({b.x0, b.y0}, machine, paper),
             m1 = to_machine({b.x1, b.y1}, machine, paper);
  const double lx = std::min(m0.x, m1.x), hx = std::max(m0.x, m1.x);
  const double ly = std::min(m0.y, m1.y), hy = std::max(m0.y, m1.y);
  if (machine.dialect == Dialect::hpgl) {
    const double u = kHpglUnitsPerMm;
    const double dx = excess(lx, hx, double(paper.hpgl_x_min), double(paper.hpgl_x_max)) / u;
    const double dy = excess(ly, hy, double(paper.hpgl_y_min), double(paper.hpgl_y_max)) / u;
    if (dx > 0.5 / u || dy > 0.5 / u)
      return refuse(
          WriterStatus::outside_device,
          "the ink leaves the " + machine.name + " " + paper.name + " window (hard clip " +
              std::to_string(paper.hpgl_x_min) + ".." + std::to_string(paper.hpgl_x_max) + " x " +
              std::to_string(paper.hpgl_y_min) + ".." + std::to_string(paper.hpgl_y_max) +
              " plotter units) by " +
              along(dx > 0.5 / u ? dx : 0, dy > 0.5 / u ? dy : 0, "device X", "device Y"));
    return WriterStatus::ok;
  }
  const double x_min = machine.flip_x ? -machine.travel_x : 0,
               x_max = machine.flip_x ? 0 : machine.travel_x;
  const double y_min = machine.flip_y ? -machine.travel_y : 0,
               y_max = machine.flip_y ? 0 : machine.travel_y;
  const double dx = excess(lx, hx, x_min, x_max), dy = excess(ly, hy, y_min, y_max);
  if (dx > kSlack || dy > kSlack)
    return refuse(WriterStatus::outside_travel,
                  "the plot exceeds the travel of " + machine.name + " (X " +
                      format_number(x_min, 1) + ".." + format_number(x_max, 1) + ", Y " +
                      format_number(y_min, 1) + ".." + format_number(y_max, 1) + " mm) by " +
                      along(dx, dy, "X", "Y"));
  return WriterStatus::ok;
}

void save_lines(const std::string& path, const std::vector<OutputLine>& lines) {
  write_file_atomically(path, [&](std::ostream& out) {
    for (const OutputLine& line : lines) out << line.text << '\n';
  });
}

std::size_t byte_count(const std::vector<OutputLine>& lines) {
  std::size_t n = 0;
  for (const OutputLine& line : lines) n += line.text.size() + 1;
  return n;
}

}  // namespace burin
