// Marks -> pen paths: width by passes, simplification, merging, ordering, time estimate
// (docs/planning.md). Deterministic: the same marks and options give the same plan.
#pragma once
#include <vector>

#include "burin/core/mark.hpp"
#include "burin/gcode/penpath.hpp"
#include "burin/machine/profile.hpp"

namespace burin::gcode {

struct PlanOptions {
  int passes = 0;                // 0 = auto (ceil(w_max / nib)), else a fixed number N >= 1
  double improve_seconds = 4.0;  // s, safety cap on the 2-opt / Or-opt pass (the work budget
                                 // is a deterministic move-evaluation count; see planning.md)
  bool improve = true;           // run 2-opt / Or-opt after greedy nearest neighbour
  bool z_pressure = false;       // brush pens: one pass, width -> Z depth (G-code, z_axis only)
  bool order = true;             // false: keep the marks' input order (pens still grouped)
};

// Pen-down points (each pass of each mark counts its spine points) a plan may have: 5 million
// points are kilometres of ink, far beyond any pen, and bound planning's time and memory.
inline constexpr double kMaxPassPoints = 5e6;

// Plans every mark (marks[i] -> PenPath.mark == i). Pens are plotted in ascending order.
// The marks are first moved onto the sheet by `placement` (place_drawing(), placement.hpp);
// without one they stay where they are on the machine's default paper.
Plan plan_marks(const std::vector<core::Mark>& marks, const MachineProfile& machine,
                const PlanOptions& options);
// Both throw InputError (naming the shape, without a file) when the passes would exceed
// kMaxPassPoints; nothing has been planned then.
Plan plan_marks(const std::vector<core::Mark>& marks, const MachineProfile& machine,
                const PlanOptions& options, const Placement& placement);

// Plot time in seconds: acceleration-aware trapezoid model (GRBL-like junction speeds from
// junction_deviation) with the profile's feeds, acceleration, and pen lift/drop delays.
double estimate_seconds(const Plan& plan, const MachineProfile& machine);

// Recomputes plan.stats (lengths, lifts, estimated time) from plan.paths.
PlanStats compute_stats(const Plan& plan, const MachineProfile& machine);

}  // namespace burin::gcode
