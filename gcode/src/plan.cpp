// plan_marks: passes per mark -> simplify -> order (marks stay whole) -> merge touching ends.
#include "burin/gcode/plan.hpp"

#include <algorithm>
#include <map>

#include "burin/gcode/machine_map.hpp"
#include "burin/gcode/order.hpp"
#include "burin/gcode/passes.hpp"

namespace burin {
namespace {

// All pen-down paths of one mark, drawn one after the other; reversible as a whole.
struct MarkUnit {
  int mark = -1;
  std::vector<PenPath> paths;
  Vec2 start() const { return paths.front().points.front(); }
  Vec2 end() const { return paths.back().points.back(); }
  void reverse() {
    std::reverse(paths.begin(), paths.end());
    for (PenPath& p : paths) {
      std::reverse(p.points.begin(), p.points.end());
      std::reverse(p.z.begin(), p.z.end());
    }
  }
};

// Brush pens: one pass along the spine, pen depth from width (z_down at 0, z_max_depth at the
// widest mark of the plan).
PenPath pressure_path(const Mark& m, const MachineProfile& machine, double widest) {
  PenPath p;
  for (const MarkPoint& q : m.points) {
    if (!p.points.empty() && distance(p.points.back(), {q.x, q.y}) < 1e-9) continue;
    p.points.push_back({q.x, q.y});
    const double f = widest > 0 ? std::clamp(q.width / widest, 0.0, 1.0) : 0;
    p.z.push_back(machine.z_down + f * (machine.z_max_depth - machine.z_down));
  }
  return p;
}

MarkUnit plan_mark(const Mark& m, int index, const MachineProfile& machine,
                   const PlanOptions& options, double widest) {
  MarkUnit unit;
  unit.mark = index;
  const double tolerance = machine.simplify_tolerance;
  if (options.z_pressure) {
    PenPath p = pressure_path(m, machine, widest);
    if (!p.points.empty()) unit.paths.push_back(std::move(p));
  } else {
    for (Polyline& line : mark_passes(m, machine.pen(m.pen).nib_width, options.passes)) {
      PenPath p;
      p.points = std::move(line);
      unit.paths.push_back(std::move(p));
    }
  }
  for (PenPath& p : unit.paths) {
    p.pen = m.pen;
    p.mark = index;
    simplify_polyline(p.points, &p.z, tolerance);
  }
  return unit;
}

}  // namespace

Plan plan_marks(const std::vector<Mark>& marks, const MachineProfile& machine,
                const PlanOptions& options) {
  Placement placement = unplaced(machine, machine.paper(machine.default_paper));
  placement.ink = ink_box(marks);
  return plan_marks(marks, machine, options, placement);
}

Plan plan_marks(const std::vector<Mark>& scene_marks, const MachineProfile& machine,
                const PlanOptions& options, const Placement& placement) {
  const std::vector<Mark> marks = placed_marks(scene_marks, placement);
  double widest = 0;
  for (const Mark& m : marks)
    for (const MarkPoint& q : m.points) widest = std::max(widest, q.width);
  // Pens ascending, marks in input order within a pen.
  std::map<int, std::vector<MarkUnit>> by_pen;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    MarkUnit unit = plan_mark(marks[i], int(i), machine, options, widest);
    if (!unit.paths.empty()) by_pen[marks[i].pen].push_back(std::move(unit));
  }
  Plan plan;
  plan.placement = placement;
  const Vec2 home = home_in_scene(machine, placement.paper);
  for (auto& [pen, units] : by_pen) {
    std::vector<OrderStep> order;
    if (options.order) {
      std::vector<OrderItem> items;
      items.reserve(units.size());
      for (const MarkUnit& u : units) items.push_back({u.start(), u.end()});
      order = order_greedy(items, home);
      if (options.improve) {
        ImproveOptions io;
        io.max_seconds = options.improve_seconds;
        order = improve_order(items, home, std::move(order), io);
      }
    } else {
      for (std::size_t i = 0; i < units.size(); ++i) order.push_back({i, false});
    }
    bool first_of_pen = true;
    for (const OrderStep& step : order) {
      MarkUnit& u = units[step.item];
      if (step.reversed) u.reverse();
      for (PenPath& p : u.paths) {
        // Merge: a path that starts where the previous one ended keeps the pen down.
        p.joined =
            !first_of_pen && !plan.paths.empty() &&
            distance(plan.paths.back().points.back(), p.points.front()) <= machine.merge_tolerance;
        first_of_pen = false;
        plan.paths.push_back(std::move(p));
      }
    }
  }
  plan.stats = compute_stats(plan, machine);
  return plan;
}

}  // namespace burin
