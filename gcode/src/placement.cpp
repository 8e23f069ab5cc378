// Paper layout: orientation, centring, fitting, margins -> one scene-to-paper transform.
#include "burin/gcode/placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "burin/base/error.hpp"
#include "burin/base/number_format.hpp"
#include "burin/base/text_table.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/machine_map.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

constexpr TextRow<PlacementStatus> kStatusTable[] = {
    {PlacementStatus::ok, "ok"},
    {PlacementStatus::bad_rotate, "expected 0, 90, 180 or 270 (degrees counter-clockwise)"},
    {PlacementStatus::bad_scale, "expected a positive number up to 1e6"},
    {PlacementStatus::fit_with_scale, "--fit chooses the scale itself; give --fit or --scale"},
    {PlacementStatus::rotate_with_orientation,
     "--rotate fixes the turn itself; give --rotate or --orientation"},
    {PlacementStatus::no_room, "the margins leave no room on the sheet the machine can reach"},
    {PlacementStatus::bad_offset, "expected X,Y mm within -1e6 .. 1e6"},
};

// Beyond these a placed coordinate loses its digits (1e308 + x == 1e308): every mark collapses
// to a point, is dropped, and the "plot" is empty; with them the fit check sees real ink.
constexpr double kMaxScale = 1e6, kMaxOffset = 1e6;  // -, mm

constexpr double kSlack = 1e-6;  // mm

BBox empty_box() {
  constexpr double big = std::numeric_limits<double>::max();
  return {big, big, -big, -big};
}
bool is_empty(const BBox& b) {
  return b.x0 > b.x1 || b.y0 > b.y1;
}
void grow(BBox& b, Vec2 p) {
  b.x0 = std::min(b.x0, p.x), b.y0 = std::min(b.y0, p.y);
  b.x1 = std::max(b.x1, p.x), b.y1 = std::max(b.y1, p.y);
}
bool inside(const BBox& inner, const BBox& outer) {
  return is_empty(inner) || (inner.x0 >= outer.x0 - kSlack && inner.y0 >= outer.y0 - kSlack &&
                             inner.x1 <= outer.x1 + kSlack && inner.y1 <= outer.y1 + kSlack);
}
// How far `inner` sticks out of `outer` on its worst side; 0 if inside.
double overflow(const BBox& inner, const BBox& outer) {
  if (is_empty(inner)) return 0;
  return std::max(
      {0.0, outer.x0 - inner.x0, outer.y0 - inner.y0, inner.x1 - outer.x1, inner.y1 - outer.y1});
}
Vec2 centre_of(const BBox& b) {
  return {(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2};
}

// Counter-clockwise as seen on the sheet; scene y points down, so +90 takes right to up.
Vec2 turn(Vec2 p, int degrees) {
  switch (degrees) {
    case 90:
      return {p.y, -p.x};
    case 180:
      return {-p.x, -p.y};
    case 270:
      return {-p.y, p.x};
    default:
      return p;
  }
}

BBox turned_box(const BBox& b, int degrees, double scale) {
  BBox out = empty_box();
  for (Vec2 corner : {Vec2{b.x0, b.y0}, Vec2{b.x1, b.y0}, Vec2{b.x0, b.y1}, Vec2{b.x1, b.y1}})
    grow(out, turn(corner, degrees) * scale);
  return out;
}

// The part of the sheet the pen can reach: machine travel (GRBL) or hard-clip window (HP-GL),
// brought back to paper mm through the machine mapping.
BBox reach_on_paper(const MachineProfile& m, const PaperProfile& paper) {
  const machine::MachineBox reach = m.dialect_part().reach(m, paper);
  BBox b = empty_box();
  grow(b, to_scene(reach.lo, m, paper));
  grow(b, to_scene(reach.hi, m, paper));
  return b;
}

BBox margin_box(const Placement& p) {
  return {p.margins.left, p.margins.top, p.paper.width - p.margins.right,
          p.paper.height - p.margins.bottom};
}

// Inside the margins and within the machine's reach.
BBox usable_area(const MachineProfile& m, const Placement& p) {
  const BBox reach = reach_on_paper(m, p.paper), sheet = margin_box(p);
  return {std::max(reach.x0, sheet.x0), std::max(reach.y0, sheet.y0), std::min(reach.x1, sheet.x1),
          std::min(reach.y1, sheet.y1)};
}

[[noreturn]] void refuse(const char* option, PlacementStatus status, const std::string& detail) {
  throw InputError("", option, std::string(placement_status_description(status)) + detail);
}

// Scale and shift for one turn. Centring goes to the centre of the margin box; fitting keeps
// the drawing, so centred, inside the usable area.
void finish(Placement& p, int degrees, const BBox& subject) {
  const LayoutOptions& o = p.options;
  const BBox sheet = margin_box(p);
  const Vec2 c = centre_of(sheet);
  p.rotate = degrees;
  p.scale = o.scale;
  if (o.fit) {
    const BBox t = turned_box(subject, degrees, 1);
    const double room_x = std::min(c.x - p.usable.x0, p.usable.x1 - c.x);
    const double room_y = std::min(c.y - p.usable.y0, p.usable.y1 - c.y);
    double s = std::numeric_limits<double>::infinity();
    if (t.width() > 0) s = std::min(s, room_x / (t.width() / 2));
    if (t.height() > 0) s = std::min(s, room_y / (t.height() / 2));
    if (!(s > 0)) refuse("--margin", PlacementStatus::no_room, " to centre the drawing in");
    p.scale = std::isfinite(s) ? s : 1;
  }
  if (p.centred) {
    p.shift = c - centre_of(turned_box(subject, degrees, p.scale));
  } else {
    const BBox t = turned_box(p.canvas, degrees, p.scale);
    p.shift = Vec2{sheet.x0, sheet.y0} - Vec2{t.x0, t.y0};
  }
  p.shift = p.shift + o.offset;
}

bool sheet_is_portrait(const PaperProfile& paper) {
  return paper.width <= paper.height;
}

std::string join_ways(const std::vector<std::string>& ways) {
  std::string s;
  for (std::size_t i = 0; i < ways.size(); ++i)
    s += (i == 0 ? "" : i + 1 == ways.size() ? " or " : ", ") + ways[i];
  return s;
}

}  // namespace

const char* placement_status_description(PlacementStatus status) {
  return text_of(kStatusTable, status, "unknown placement status");
}

Vec2 Placement::apply(Vec2 scene) const {
  return turn(scene, rotate) * scale + shift;
}

BBox Placement::apply(BBox scene) const {
  if (is_empty(scene)) return scene;
  BBox b = turned_box(scene, rotate, scale);
  return {b.x0 + shift.x, b.y0 + shift.y, b.x1 + shift.x, b.y1 + shift.y};
}

Placement unplaced(const MachineProfile& machine, const PaperProfile& paper) {
  Placement p;
  p.paper = paper;
  p.margins = paper.margin;
  p.canvas = {0, 0, paper.width, paper.height};
  p.ink = empty_box();
  p.usable = usable_area(machine, p);
  p.options.paper = paper.name;  // so a hint tries other layouts on this very sheet
  p.placed = true;
  return p;
}

Placement effective_placement(const Placement& placement, const MachineProfile& machine) {
  if (placement.placed) return placement;
  return unplaced(machine, machine.paper(machine.default_paper));
}

Placement place_drawing(const MachineProfile& machine, const LayoutOptions& o, Vec2 canvas,
                        BBox ink) {
  if (o.rotate != -1 && o.rotate != 0 && o.rotate != 90 && o.rotate != 180 && o.rotate != 270)
    refuse("--rotate", PlacementStatus::bad_rotate, ", got " + std::to_string(o.rotate));
  if (!(o.scale > 0) || !(o.scale <= kMaxScale))
    refuse("--scale", PlacementStatus::bad_scale, ", got " + format_short(o.scale));
  if (!(std::abs(o.offset.x) <= kMaxOffset) || !(std::abs(o.offset.y) <= kMaxOffset))
    refuse("--offset", PlacementStatus::bad_offset,
           ", got " + format_short(o.offset.x) + "," + format_short(o.offset.y));
  if (o.fit && o.scale != 1) refuse("--scale", PlacementStatus::fit_with_scale, "");
  if (o.rotate >= 0 && o.orientation != Orientation::automatic)
    refuse("--rotate", PlacementStatus::rotate_with_orientation, "");
  Placement base;
  base.paper = machine.paper(o.paper.empty() ? machine.default_paper : o.paper);
  base.options = o;
  base.options.paper = base.paper.name;
  base.placed = true;
  base.margins = o.margin_set ? o.margin : base.paper.margin;
  base.canvas = {0, 0, canvas.x, canvas.y};
  base.ink = ink;
  base.centred = o.centre != Centring::none || o.fit;
  base.usable = usable_area(machine, base);
  if (base.usable.x0 >= base.usable.x1 || base.usable.y0 >= base.usable.y1)
    refuse("--margin", PlacementStatus::no_room,
           " (" + base.paper.name + " " + format_fixed(base.paper.width, 1) + " x " +
               format_fixed(base.paper.height, 1) + " mm)");
  const BBox subject = o.centre == Centring::ink && !is_empty(ink) ? ink : base.canvas;

  auto at = [&](int degrees) {
    Placement p = base;
    finish(p, degrees, subject);
    return p;
  };
  if (o.rotate >= 0) return at(o.rotate);
  const bool portrait = sheet_is_portrait(base.paper);
  if (o.orientation == Orientation::portrait) return at(portrait ? 0 : 90);
  if (o.orientation == Orientation::landscape)
    return at(base.paper.width >= base.paper.height ? 0 : 90);
  // Automatic: as drawn unless only the turned drawing fits (with --fit: turned if that gives
  // the larger scale). The subject decides first; the ink alone decides a canvas too big
  // for the sheet both ways.
  Placement straight = at(0), turned = at(90);
  turned.turned_to_fit = true;
  auto fits = [](const Placement& p, const BBox& box) { return inside(p.apply(box), p.usable); };
  if (o.fit) return turned.scale > straight.scale * (1 + 1e-9) ? turned : straight;
  if (fits(straight, subject)) return straight;
  if (fits(turned, subject)) return turned;
  if (fits(straight, ink)) return straight;
  if (fits(turned, ink)) return turned;
  // Neither turn holds the ink with its mark widths: the one it overflows less. The writer
  // checks the pen's centre lines, so that turn may still plot; if not, its refusal offers the
  // better turn's fit.
  return overflow(turned.apply(ink), turned.usable) < overflow(straight.apply(ink), straight.usable)
             ? turned
             : straight;
}

std::string placement_summary(const Placement& p) {
  std::string s = "placed on " + p.paper.name + " (" + format_fixed(p.paper.width, 1) + " x " +
                  format_fixed(p.paper.height, 1) + " mm)";
  std::vector<std::string> parts;
  if (p.rotate != 0)
    parts.push_back("turned " + std::to_string(p.rotate) + " degrees counter-clockwise" +
                    (p.turned_to_fit ? " to fit" : ""));
  if (p.centred) parts.push_back(p.options.centre == Centring::ink ? "ink centred" : "centred");
  if (p.scale != 1) parts.push_back("scale " + format_fixed(p.scale, 3));
  if (p.options.offset != Vec2{})
    parts.push_back("offset " + format_fixed(p.options.offset.x, 2) + "," +
                    format_fixed(p.options.offset.y, 2) + " mm");
  const Margins& m = p.margins;
  if (m.top != 0 || m.right != 0 || m.bottom != 0 || m.left != 0)
    parts.push_back("margins " + format_fixed(m.top, 1) + "," + format_fixed(m.right, 1) + "," +
                    format_fixed(m.bottom, 1) + "," + format_fixed(m.left, 1) + " mm");
  if (parts.empty()) return s + ", as drawn";
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i == 0 ? ": " : ", ") + parts[i];
  return s;
}

std::string placement_hint(const Placement& p, const MachineProfile& machine) {
  if (is_empty(p.ink)) return "";
  auto works = [&](const LayoutOptions& o) -> std::optional<Placement> {
    try {
      Placement q = place_drawing(machine, o, {p.canvas.x1, p.canvas.y1}, p.ink);
      if (inside(q.apply(p.ink), q.usable)) return q;
    } catch (const InputError&) {
    }
    return std::nullopt;
  };
  std::vector<std::string> ways;
  LayoutOptions turned = p.options;
  std::string turned_option;
  if (p.options.rotate >= 0 || p.paper.width == p.paper.height) {
    turned.rotate = (p.rotate + 90) % 360, turned.orientation = Orientation::automatic;
    turned_option = "--rotate " + std::to_string(turned.rotate);
  } else {
    // Upright on a portrait sheet (or turned on a landscape one) reads as portrait.
    const bool reads_portrait = (p.rotate % 180 == 0) == sheet_is_portrait(p.paper);
    turned.orientation = reads_portrait ? Orientation::landscape : Orientation::portrait;
    turned_option = reads_portrait ? "--orientation landscape" : "--orientation portrait";
  }
  if (works(turned)) ways.push_back("turned (" + turned_option + ")");
  if (!p.centred) {
    LayoutOptions c = p.options;
    c.centre = Centring::canvas;
    if (works(c)) {
      ways.push_back("centred (--center)");
    } else {
      c.centre = Centring::ink;
      if (works(c)) ways.push_back("with its ink centred (--center ink)");
    }
  }
  if (!p.options.fit) {
    LayoutOptions f = p.options;
    f.fit = true, f.scale = 1, f.rotate = p.rotate, f.orientation = Orientation::automatic;
    if (std::optional<Placement> q = works(f))
      ways.push_back("scaled by " + format_fixed(q->scale, 2) + " (--fit)");
  }
  if (ways.empty()) return "";
  return "; it fits " + join_ways(ways);
}

BBox ink_box(const std::vector<Mark>& marks) {
  BBox b = empty_box();
  for (const Mark& m : marks)
    for (const MarkPoint& q : m.points) {
      const double r = q.width / 2;
      grow(b, {q.x - r, q.y - r});
      grow(b, {q.x + r, q.y + r});
    }
  return b;
}

std::vector<Mark> placed_marks(const std::vector<Mark>& marks, const Placement& placement) {
  std::vector<Mark> out = marks;
  if (placement.identity()) return out;
  for (Mark& m : out)
    for (MarkPoint& q : m.points) {
      const Vec2 v = placement.apply(Vec2{q.x, q.y});
      q.x = v.x, q.y = v.y;
      q.width *= placement.scale;
    }
  return out;
}

}  // namespace burin::gcode
