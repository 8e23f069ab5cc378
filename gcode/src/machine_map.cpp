#include "burin/gcode/machine_map.hpp"

namespace burin {
namespace {

// Scene mm -> paper-corner frame of the GRBL origin (still mm, axes into the paper).
Vec2 from_origin_corner(Vec2 p, Origin origin, const PaperProfile& paper) {
  switch (origin) {
    case Origin::top_left:
      return p;
    case Origin::bottom_left:
      return {p.x, paper.height - p.y};
    case Origin::top_right:
      return {paper.width - p.x, p.y};
    case Origin::bottom_right:
      return {paper.width - p.x, paper.height - p.y};
  }
  return p;
}

Vec2 hpgl_centre(const PaperProfile& paper) {
  // Whole plotter units, so centring adds no half-unit shift on top of the writer's rounding.
  return {double((paper.hpgl_x_min + paper.hpgl_x_max) / 2),
          double((paper.hpgl_y_min + paper.hpgl_y_max) / 2)};
}

}  // namespace

Vec2 to_machine(Vec2 s, const MachineProfile& machine, const PaperProfile& paper) {
  if (machine.dialect == Dialect::hpgl) {
    const Vec2 c = hpgl_centre(paper);
    const double u = s.x - paper.width / 2, v = s.y - paper.height / 2;  // from paper centre
    if (paper.hpgl_rotate) return {c.x + v * kHpglUnitsPerMm, c.y + u * kHpglUnitsPerMm};
    return {c.x + u * kHpglUnitsPerMm, c.y - v * kHpglUnitsPerMm};
  }
  Vec2 m = from_origin_corner(s, machine.origin, paper);
  if (machine.flip_x) m.x = -m.x;
  if (machine.flip_y) m.y = -m.y;
  return {m.x + machine.offset_x, m.y + machine.offset_y};
}

Vec2 to_scene(Vec2 m, const MachineProfile& machine, const PaperProfile& paper) {
  if (machine.dialect == Dialect::hpgl) {
    const Vec2 c = hpgl_centre(paper);
    double u = 0, v = 0;
    if (paper.hpgl_rotate) {
      v = (m.x - c.x) / kHpglUnitsPerMm;
      u = (m.y - c.y) / kHpglUnitsPerMm;
    } else {
      u = (m.x - c.x) / kHpglUnitsPerMm;
      v = (c.y - m.y) / kHpglUnitsPerMm;
    }
    return {u + paper.width / 2, v + paper.height / 2};
  }
  Vec2 p{m.x - machine.offset_x, m.y - machine.offset_y};
  if (machine.flip_x) p.x = -p.x;
  if (machine.flip_y) p.y = -p.y;
  return from_origin_corner(p, machine.origin, paper);  // each corner mapping is its own inverse
}

Vec2 home_in_scene(const MachineProfile& machine, const PaperProfile& paper) {
  Vec2 zero{0, 0};
  if (machine.dialect == Dialect::hpgl) zero = {double(paper.hpgl_x_min), double(paper.hpgl_y_min)};
  return to_scene(zero, machine, paper);
}

Vec2 home_in_scene(const MachineProfile& machine) {
  for (const PaperProfile& paper : machine.papers)
    if (paper.name == machine.default_paper) return home_in_scene(machine, paper);
  return {0, 0};
}

}  // namespace burin
