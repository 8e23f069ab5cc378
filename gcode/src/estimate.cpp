// Plot statistics and the time estimate: a trapezoid velocity profile per move sequence with
// GRBL-style junction speeds (junction deviation), plus pen lift/drop delays.
#include <algorithm>
#include <cmath>

#include "burin/gcode/plan.hpp"
#include "burin/machine/machine_map.hpp"
#include "writer_parts.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

// Where the pen rests before and after the plot, in the plan's sheet mm.
Vec2 plan_home(const Plan& plan, const MachineProfile& machine) {
  return home_in_scene(machine, effective_placement(plan.placement, machine).paper);
}

// Time to run a polyline that starts and ends at rest, with cruise speed v (mm/s) and
// acceleration a (mm/s^2); corners slow down as GRBL's planner does.
double polyline_seconds(const Polyline& pts, double v, double a, double junction_deviation) {
  const std::size_t n = pts.size();
  if (n < 2) return 0;
  std::vector<double> len(n - 1), vmax(n, 0.0);  // vmax: speed limit at each vertex
  for (std::size_t i = 0; i + 1 < n; ++i) len[i] = distance(pts[i], pts[i + 1]);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 d0 = pts[i] - pts[i - 1], d1 = pts[i + 1] - pts[i];
    const double l0 = length(d0), l1 = length(d1);
    if (l0 <= 0 || l1 <= 0) {
      vmax[i] = v;
      continue;
    }
    // cos of the angle between the incoming reversed and the outgoing direction (GRBL).
    const double cos_theta = -dot(d0, d1) / (l0 * l1);
    if (cos_theta > 0.999999) {
      vmax[i] = 0;
      continue;
    }  // reversal
    if (cos_theta < -0.999999) {
      vmax[i] = v;
      continue;
    }  // straight
    const double sin_half = std::sqrt(0.5 * (1 - cos_theta));
    vmax[i] = std::min(v, std::sqrt(a * junction_deviation * sin_half / (1 - sin_half)));
  }
  // Backward then forward pass: reachable speeds under the acceleration limit.
  for (std::size_t i = n - 1; i-- > 0;)
    vmax[i] = std::min(vmax[i], std::sqrt(vmax[i + 1] * vmax[i + 1] + 2 * a * len[i]));
  for (std::size_t i = 1; i < n; ++i)
    vmax[i] = std::min(vmax[i], std::sqrt(vmax[i - 1] * vmax[i - 1] + 2 * a * len[i - 1]));
  double t = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double v0 = vmax[i], v1 = vmax[i + 1], L = len[i];
    // Peak speed of the trapezoid (or triangle) between v0 and v1 over L.
    const double vp = std::min(v, std::sqrt((2 * a * L + v0 * v0 + v1 * v1) / 2));
    const double accel = (vp - v0) / a, decel = (vp - v1) / a;
    const double d_acc = (vp * vp - v0 * v0) / (2 * a), d_dec = (vp * vp - v1 * v1) / (2 * a);
    const double cruise = std::max(0.0, L - d_acc - d_dec) / vp;
    t += std::max(0.0, accel) + std::max(0.0, decel) + (vp > 0 ? cruise : 0);
  }
  return t;
}

}  // namespace

PlanStats compute_stats(const Plan& plan, const MachineProfile& machine) {
  PlanStats s;
  Vec2 at = plan_home(plan, machine);
  for (const PenPath& p : plan.paths) {
    if (p.points.empty()) continue;
    if (p.joined)
      s.pen_down_mm += distance(at, p.points.front());
    else
      s.pen_up_mm += distance(at, p.points.front()), ++s.pen_lifts;
    for (std::size_t i = 1; i < p.points.size(); ++i)
      s.pen_down_mm += distance(p.points[i - 1], p.points[i]);
    at = p.points.back();
  }
  if (!plan.paths.empty()) s.pen_up_mm += distance(at, plan_home(plan, machine));
  s.estimated_seconds = estimate_seconds(plan, machine);
  return s;
}

double estimate_seconds(const Plan& plan, const MachineProfile& machine) {
  return dialect_writer(machine.dialect).estimate_seconds(plan, machine);
}

double trapezoid_seconds(const Plan& plan, const MachineProfile& machine, double lift_s,
                         double drop_s) {
  const double a = machine.acceleration, jd = machine.junction_deviation;
  const double draw = machine.draw_feed / 60, travel = machine.travel_feed / 60;
  double t = 0;
  Vec2 at = plan_home(plan, machine);
  Polyline down;  // the current pen-down run (merged paths run without stopping)
  auto flush = [&] {
    t += polyline_seconds(down, draw, a, jd);
    down.clear();
  };
  for (const PenPath& p : plan.paths) {
    if (p.points.empty()) continue;
    if (!p.joined) {
      if (!down.empty()) t += lift_s;
      flush();
      t += polyline_seconds({at, p.points.front()}, travel, a, jd);
      t += drop_s;
    }
    if (down.empty() || !p.joined) down.push_back(p.points.front());
    down.insert(down.end(), p.points.begin() + (p.joined ? 0 : 1), p.points.end());
    at = p.points.back();
  }
  if (!down.empty()) {
    flush();
    t += lift_s;
    t += polyline_seconds({at, plan_home(plan, machine)}, travel, a, jd);
  }
  return t;
}

}  // namespace burin::gcode
