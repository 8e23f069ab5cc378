// Scene millimetres (origin top-left of the paper, y down) <-> machine units, per profile.
// The only place this mapping lives: the writers use to_machine(), the simulator to_scene().
//
// GRBL (units mm): the paper's corner named by `origin` sits at machine zero, axes pointing into
// the paper; flip_x / flip_y negate an axis (machines homed at max with negative work space);
// then offset_x / offset_y are added. Machine travel is [0, travel] per axis, or [-travel, 0]
// for a flipped axis.
// HPGL (units plotter units, 40 per mm, y up): the paper is centred on its device window
// (hpgl_x_min..hpgl_x_max, hpgl_y_min..hpgl_y_max); hpgl_rotate turns the page 90 degrees so the
// scene x axis runs along device +Y (burin rotates itself; no RO instruction is sent).
#pragma once
#include "burin/base/geometry.hpp"
#include "burin/gcode/profile.hpp"

namespace burin {

inline constexpr double kHpglUnitsPerMm = 40.0;

Vec2 to_machine(Vec2 scene_mm, const MachineProfile& machine,
                const PaperProfile& paper);  // mm or plotter units
Vec2 to_scene(Vec2 machine_units, const MachineProfile& machine, const PaperProfile& paper);

// Where the pen rests between plots (machine zero; HPGL: the window's lower-left corner), in
// scene mm, for the given paper or the machine's default paper.
Vec2 home_in_scene(const MachineProfile& machine, const PaperProfile& paper);
Vec2 home_in_scene(const MachineProfile& machine);

}  // namespace burin
