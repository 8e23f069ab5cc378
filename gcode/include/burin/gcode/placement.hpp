// Paper layout (docs/layout.md): ONE transform from scene mm (the canvas: origin top-left, y
// down) to paper mm (origin at the sheet's top-left corner, y down). It is computed once,
// before planning, and the plan carries it: G-code, HP-GL, SVG, stats, plot and preview all
// draw the placed plan, and machine_map then maps paper mm to machine units.
//
//   paper = scale * turn(scene) + shift,  turn = a multiple of 90 degrees counter-clockwise as
//   seen looking at the sheet (IPP/CUPS "landscape" turns +90 the same way).
#pragma once
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/core/mark.hpp"
#include "burin/machine/profile.hpp"

namespace burin::gcode {

enum class Orientation {
  automatic,  // as drawn; turned 90 degrees only when it fits the sheet just that way
  portrait,   // the drawing's top along a short edge of the sheet
  landscape,  // the drawing's top along a long edge of the sheet
};
enum class Centring { none, canvas, ink };

struct LayoutOptions {
  std::string paper;  // "" = the machine's default_paper; a profile name, A4, Letter, 300x200mm
  Orientation orientation = Orientation::automatic;
  int rotate = -1;  // degrees counter-clockwise on the sheet (0, 90, 180, 270); -1 = orientation
  Centring centre = Centring::none;
  bool fit = false;         // scale uniformly to the largest size inside the margins (and centre)
  double scale = 1;         // uniform factor; 1 with fit
  Vec2 offset;              // mm on the sheet (x right, y down), added last
  bool margin_set = false;  // false = the paper's profile margin
  Margins margin;           // mm
};

// Stable numbers; descriptions in placement_status_description().
enum class PlacementStatus : int {
  ok = 0,
  bad_rotate = 1,               // --rotate other than 0, 90, 180, 270
  bad_scale = 2,                // scale not a positive finite number
  fit_with_scale = 3,           // --fit and --scale together
  rotate_with_orientation = 4,  // --rotate and --orientation portrait|landscape together
  no_room = 5,                  // the margins (and the machine's reach) leave no area on the sheet
  bad_offset = 6,               // an offset beyond any sheet (coordinates would lose precision)
};
const char* placement_status_description(PlacementStatus status);

struct Placement {
  PaperProfile paper;  // the sheet, as it lies on the machine
  Margins margins;     // mm, in effect (options or the paper's profile margin)
  int rotate = 0;      // degrees counter-clockwise on the sheet
  double scale = 1;
  Vec2 shift;                  // mm, added after turning and scaling
  bool turned_to_fit = false;  // automatic orientation turned it (the summary says so)
  bool centred = false;
  // Paper mm the ink may use: inside the margins, the machine travel (GRBL) and the device's
  // hard-clip window (HP-GL).
  BBox usable;
  // What was placed, in scene mm, and how: for messages that suggest another placement.
  BBox canvas, ink;  // ink: bounding box of the marks' outlines; empty (x0 > x1) if no marks
  LayoutOptions options;
  bool placed = false;  // set by place_drawing() and unplaced(); false in a hand-built Plan

  Vec2 apply(Vec2 scene) const;  // scene mm -> paper mm
  BBox apply(BBox scene) const;
  bool identity() const { return rotate == 0 && scale == 1 && shift == Vec2{}; }
};

// Places a canvas (scene mm, 0..canvas.x by 0..canvas.y) with the given ink box. Throws
// InputError naming the option for contradictory options, an unknown paper or no room.
Placement place_drawing(const MachineProfile& machine, const LayoutOptions& options, Vec2 canvas,
                        BBox ink);
// The plan's placement when there is no layout: the default paper, nothing moved.
Placement unplaced(const MachineProfile& machine, const PaperProfile& paper);
// `placement`, or for a hand-built Plan (placed == false) the machine's default paper unmoved.
Placement effective_placement(const Placement& placement, const MachineProfile& machine);

// "on A4 (210 x 297 mm): turned 90 degrees to fit, centred, scale 0.71".
std::string placement_summary(const Placement& placement);
// For a refusal: which other layout would make the ink fit, e.g.
// "; it fits turned (--orientation landscape) or scaled by 0.71 (--fit)"; "" if none helps.
std::string placement_hint(const Placement& placement, const MachineProfile& machine);

// Bounding box of the marks' outlines (spine points +- half width), scene mm.
BBox ink_box(const std::vector<core::Mark>& marks);
// The marks moved onto the sheet: points through apply(), widths times scale.
std::vector<core::Mark> placed_marks(const std::vector<core::Mark>& marks,
                                     const Placement& placement);

}  // namespace burin::gcode
