// plan_marks: passes per mark -> simplify -> order (marks stay whole, loops entered anywhere)
// -> merge touching ends.
#include "burin/gcode/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "burin/base/error.hpp"

#include "burin/gcode/order.hpp"
#include "burin/gcode/passes.hpp"
#include "burin/machine/machine_map.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode {
namespace {

// The pen-down paths of one mark, drawn one after the other: the passes form one unit with two
// free ends, reversible as a whole (serpentine order from mark_passes). A closed unit holds its
// passes as rings instead, the first a closed path, and is entered at any point of that first
// ring (enter_loop).
struct MarkUnit {
  int mark = -1;
  std::vector<PenPath> paths;
  bool closed = false;
  // Closed unit: ring j is paths[ring_begin[j]] up to the next ring's begin. A whole ring is one
  // closed path; a broken ring (a pass the width leaves out somewhere) its drawn arcs in order
  // along the spine.
  std::vector<std::size_t> ring_begin;
  std::vector<char> join_next;  // per path of a broken ring: pen down to the ring's next arc
  Vec2 start() const { return paths.front().points.front(); }
  std::size_t start_size() const { return paths.front().points.size(); }
  Vec2 end() const { return paths.back().points.back(); }
  bool whole_rings() const { return ring_begin.size() == paths.size(); }
  void reverse() {
    std::reverse(paths.begin(), paths.end());
    for (PenPath& p : paths) reverse_path(p);
  }
  // Closed unit: every ring starts and ends at its point nearest where the previous one ended
  // (the first at vertex `entry`), rings alternating direction; each ring is cut there, the
  // parts after the cut first, so the drawn segments stay exactly the pass's own. A whole
  // ring's second part is joined to the first (its ends are within the merge tolerance); a
  // broken ring's arcs follow one another, the pen down over a gap where the move stays inside
  // the outline (join_next), else lifted (the merge tolerance still joins arcs that touch). A
  // hop between rings no longer than `join_hop` (mm, the nib) keeps the pen down: the passes'
  // ink overlaps there.
  void enter_loop(std::size_t entry, double join_hop) {
    std::vector<PenPath> out;
    Vec2 at = paths.front().points[entry];
    for (std::size_t j = 0; j < ring_begin.size(); ++j) {
      const std::size_t b = ring_begin[j];
      const std::size_t e = j + 1 < ring_begin.size() ? ring_begin[j + 1] : paths.size();
      std::size_t piece = b, v = entry;
      if (j > 0) nearest_vertex(b, e, at, piece, v);
      const PenPath& p = paths[piece];
      std::vector<PenPath> ring{slice(p, v, p.points.size() - 1)};
      std::vector<std::size_t> from{piece};  // which arc each part is
      for (std::size_t k = piece + 1; k < e; ++k) ring.push_back(paths[k]), from.push_back(k);
      for (std::size_t k = b; k < piece; ++k) ring.push_back(paths[k]), from.push_back(k);
      ring.push_back(slice(p, 0, v)), from.push_back(piece);
      // Pen down into a part from the one drawn before it: a whole ring's two parts meet; a
      // broken ring's part t follows arc from[t - 1] going forward (that arc's join_next), and
      // on the way back, reversed, it follows the part after it: from[t]'s own join_next.
      std::vector<char> down(ring.size(), e - b == 1);
      if (e - b > 1)
        for (std::size_t t = 0; t < ring.size(); ++t)
          down[t] = j % 2 ? join_next[from[t]] : t > 0 && join_next[from[t - 1]];
      if (j % 2) {  // the way back
        std::reverse(ring.begin(), ring.end());
        std::reverse(down.begin(), down.end());
        for (PenPath& q : ring) reverse_path(q);
      }
      bool first = true;
      for (std::size_t t = 0; t < ring.size(); ++t) {
        PenPath& q = ring[t];
        if (q.points.size() < 2) continue;
        q.joined = first ? j > 0 && distance(at, q.points.front()) <= join_hop : down[t] != 0;
        first = false;
        out.push_back(std::move(q));
      }
      at = p.points[v];
    }
    paths = std::move(out);
  }

 private:
  // The point of paths[b, e) nearest `at` (the first of equals).
  void nearest_vertex(std::size_t b, std::size_t e, Vec2 at, std::size_t& piece,
                      std::size_t& v) const {
    double best = distance(paths[b].points.front(), at);
    piece = b, v = 0;
    for (std::size_t k = b; k < e; ++k)
      for (std::size_t i = 0; i < paths[k].points.size(); ++i)
        if (const double d = distance(paths[k].points[i], at); d < best) best = d, piece = k, v = i;
  }
  static void reverse_path(PenPath& p) {
    std::reverse(p.points.begin(), p.points.end());
    std::reverse(p.z.begin(), p.z.end());
  }
  static PenPath slice(const PenPath& p, std::size_t from, std::size_t to) {  // inclusive
    PenPath out = p;
    out.points.assign(p.points.begin() + long(from), p.points.begin() + long(to) + 1);
    if (!p.z.empty()) out.z.assign(p.z.begin() + long(from), p.z.begin() + long(to) + 1);
    return out;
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

// A mark whose spine ends meet (within the merge tolerance) and one of whose passes is itself
// closed: its passes as rings, that one first, then the others in pass order. A pass whose
// width dips below its threshold somewhere is a broken ring (its arcs); a loop whose every
// pass is broken is not a closed unit (no ring to enter anywhere and leave where entered).
bool closed_passes(const Mark& m, double nib, const MachineProfile& machine,
                   const PlanOptions& options, MarkUnit& unit) {
  if (m.points.size() < 4) return false;
  const Vec2 a{m.points.front().x, m.points.front().y}, b{m.points.back().x, m.points.back().y};
  if (distance(a, b) > machine.merge_tolerance) return false;
  struct Arc {
    Polyline line;
    bool join_next;  // pen down to the next arc of its ring
  };
  std::vector<std::vector<Arc>> rings;  // per pass, its pieces along the spine
  int last_pass = -1;
  for (RingPiece& piece : mark_ring_pieces(m, nib, options.passes)) {
    if (piece.pass != last_pass) rings.emplace_back(), last_pass = piece.pass;
    rings.back().push_back({std::move(piece.line), piece.join_next});
  }
  auto whole = [&](const std::vector<Arc>& r) {
    return r.size() == 1 && r[0].line.size() >= 4 &&
           distance(r[0].line.front(), r[0].line.back()) <= machine.merge_tolerance;
  };
  const auto first = std::find_if(rings.begin(), rings.end(), whole);
  if (first == rings.end()) return false;
  std::rotate(rings.begin(), first, first + 1);  // the entry ring first, the rest in order
  for (std::vector<Arc>& r : rings) {
    unit.ring_begin.push_back(unit.paths.size());
    for (Arc& arc : r) {
      PenPath p;
      p.points = std::move(arc.line);
      unit.paths.push_back(std::move(p));
      unit.join_next.push_back(arc.join_next);
    }
  }
  return true;
}

MarkUnit plan_mark(const Mark& m, int index, const MachineProfile& machine,
                   const PlanOptions& options, double widest) {
  MarkUnit unit;
  unit.mark = index;
  const double tolerance = machine.simplify_tolerance, nib = machine.pen(m.pen).nib_width;
  if (options.z_pressure) {
    PenPath p = pressure_path(m, machine, widest);
    if (!p.points.empty()) unit.paths.push_back(std::move(p));
  } else if (closed_passes(m, nib, machine, options, unit)) {
    unit.closed = true;
  } else {
    for (Polyline& line : mark_passes(m, nib, options.passes)) {
      PenPath p;
      p.points = std::move(line);
      unit.paths.push_back(std::move(p));
    }
  }
  // A loop's passes correspond point for point (offsets of one spine): keep the same points in
  // all of them, so a loop entered anywhere steps to the next pass straight across the mark.
  std::vector<char> keep;
  bool joint = unit.closed && unit.whole_rings();
  for (const PenPath& p : unit.paths) joint = joint && p.points.size() == unit.start_size();
  if (joint)
    for (const PenPath& p : unit.paths) {
      const std::vector<char> k = simplify_keep(p.points, nullptr, tolerance);
      if (keep.empty()) keep = k;
      for (std::size_t i = 0; i < k.size(); ++i) keep[i] = keep[i] || k[i];
    }
  for (PenPath& p : unit.paths) {
    p.pen = m.pen;
    p.mark = index;
    if (joint)
      keep_points(p.points, &p.z, keep);
    else
      simplify_polyline(p.points, &p.z, tolerance);
  }
  return unit;
}

// The units' paths in the order given (units are copied: the caller may assemble twice).
// Merge: a path that starts where the previous one ended keeps the pen down.
std::vector<PenPath> assemble(const std::vector<MarkUnit>& units,
                              const std::vector<OrderStep>& order, double nib,
                              double merge_tolerance) {
  std::vector<PenPath> out;
  for (const OrderStep& step : order) {
    MarkUnit u = units[step.item];
    if (u.closed)
      u.enter_loop(step.entry, nib);  // left where it is entered: its direction is immaterial
    else if (step.reversed)
      u.reverse();
    for (PenPath& p : u.paths) {
      p.joined = !out.empty() && (p.joined || distance(out.back().points.back(),
                                                       p.points.front()) <= merge_tolerance);
      out.push_back(std::move(p));
    }
  }
  return out;
}

// Pen-up travel (mm) of one pen's paths from `from`, back to `home` at the end.
double pen_up_mm(const std::vector<PenPath>& paths, Vec2 from, Vec2 home) {
  double mm = 0;
  for (const PenPath& p : paths) {
    if (!p.joined) mm += distance(from, p.points.front());
    from = p.points.back();
  }
  return mm + distance(from, home);
}

// Passes multiply a mark's points: a width field of 1e6 mm asks for millions of passes of a
// 0.3 mm nib per mark, and planning them took minutes and gigabytes before anything was
// refused. Counted from the marks alone, before any pass exists.
void check_pass_budget(const std::vector<Mark>& marks, const MachineProfile& machine,
                       const PlanOptions& options) {
  double total = 0, worst_passes = 0;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const Mark& m = marks[i];
    double w_max = 0;
    for (const MarkPoint& q : m.points) w_max = std::max(w_max, q.width);
    const double nib = machine.pen(m.pen).nib_width;
    // pass_count() in double: an int would overflow for the widths this guards against.
    const double passes = options.z_pressure       ? 1.0
                          : options.passes > 0     ? double(options.passes)
                          : nib > 0 && w_max > nib ? std::ceil(w_max / nib - 1e-9)
                                                   : 1.0;
    total += passes * static_cast<double>(m.points.size());
    if (passes > worst_passes) worst_passes = passes, worst = i;
  }
  if (total <= kMaxPassPoints) return;
  const Mark& m = marks[worst];
  double w_max = 0;
  for (const MarkPoint& q : m.points) w_max = std::max(w_max, q.width);
  char what[400];
  std::snprintf(what, sizeof what,
                "the marks need %.3g pen-down points (passes x points), more than the %.0f a plan "
                "may have; the widest mark is %.4g mm wide: %.4g passes of the %g mm nib of pen "
                "%d. Lower the width field, or set a fixed number of passes (--passes N)",
                total, kMaxPassPoints, w_max, worst_passes, machine.pen(m.pen).nib_width, m.pen);
  throw InputError("", "shape " + std::to_string(m.shape_index) + " (\"" + m.shape + "\")", what);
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
  check_pass_budget(marks, machine, options);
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
  double greedy_mm = 0;
  Vec2 at = home;
  for (auto& [pen, units] : by_pen) {
    const double nib = machine.pen(pen).nib_width;
    std::vector<PenPath> paths;
    if (options.order) {
      std::vector<OrderItem> items;
      items.reserve(units.size());
      for (const MarkUnit& u : units) {
        items.push_back({u.start(), u.end(), {}});
        if (u.closed) items.back().loop = u.paths.front().points;
      }
      const std::vector<OrderStep> greedy = order_greedy(items, home);
      paths = assemble(units, greedy, nib, machine.merge_tolerance);
      const double greedy_up = pen_up_mm(paths, at, home);
      greedy_mm += greedy_up;
      if (options.improve) {
        ImproveOptions io;
        io.max_seconds = options.improve_seconds;
        std::vector<OrderStep> better = improve_order(items, home, greedy, io);
        rotate_loops(items, home, better);
        std::vector<PenPath> improved = assemble(units, better, nib, machine.merge_tolerance);
        // The moves shorten the tour of units; keep greedy's order if the drawn result is not
        // shorter after all (joins inside units, merges between them).
        if (pen_up_mm(improved, at, home) < greedy_up) paths = std::move(improved);
      }
    } else {
      std::vector<OrderStep> as_given;
      for (std::size_t i = 0; i < units.size(); ++i) as_given.push_back({i, false, 0});
      paths = assemble(units, as_given, nib, machine.merge_tolerance);
    }
    if (!paths.empty()) at = paths.back().points.back();
    plan.paths.insert(plan.paths.end(), std::make_move_iterator(paths.begin()),
                      std::make_move_iterator(paths.end()));
  }
  plan.stats = compute_stats(plan, machine);
  plan.stats.greedy_pen_up_mm = options.order ? greedy_mm : plan.stats.pen_up_mm;
  return plan;
}

}  // namespace burin::gcode
