// Host motion planner for the EBB (ebb_plan.hpp). Per run of segments with one pen state:
// junction speeds (GRBL's junction-deviation rule), a backward and a forward pass for the
// acceleration limit, then each segment as up to three phases (accelerate, cruise, decelerate),
// each one LM move whose per-motor Rate and Accel make that motor's whole-step count land at
// the phase's end in the firmware's own integer arithmetic.
#include "burin/gcode/ebb_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "burin/base/error.hpp"
#include "burin/machine/ebb_moves.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin::gcode::ebb {
namespace {

struct Segment {
  Vec2 from, to;
  double length = 0;
  Vec2 unit;
  double v_max = 0;    // mm/s: the limit, lowered where a motor would step faster than allowed
  double v_entry = 0;  // mm/s at `from` after planning
};

// GRBL's junction speed: the arc of deviation `deviation` tangent to both segments.
double junction_speed(Vec2 in, Vec2 out, double accel, double deviation) {
  const double cos_theta = -dot(in, out);
  if (cos_theta > 0.999999) return 0;       // full reversal
  if (cos_theta < -0.999999) return 1e300;  // straight on
  const double sin_half = std::sqrt(0.5 * (1 - cos_theta));
  return std::sqrt(accel * deviation * sin_half / (1 - sin_half));
}

class Emitter {
 public:
  Emitter(const EbbLimits& limits, MoveSyntax syntax, EbbPlan& plan)
      : limits_(limits), syntax_(syntax), plan_(plan) {}

  // One phase along `seg` from distance d0 to d1 (mm), speed v0 -> v1 (mm/s). Phases shorter
  // than min_move_s join the next ones into one move while the chord stays within
  // merge_tolerance of the corners it skips: the board cannot parse moves faster than that.
  void phase(const Segment& seg, double d0, double d1, double v0, double v1, bool pen_down,
             int path) {
    const double dist = d1 - d0;
    if (dist <= 0) return;
    const double seconds = 2 * dist / (v0 + v1);
    const Vec2 end = seg.from + seg.unit * d1;
    if (open_ && (pen_down != merged_.pen_down || !fits_chord(end))) flush();
    if (!open_) {
      open_ = true;
      merged_ = Merged{};
      merged_.from = seg.from + seg.unit * d0;
      merged_.v0 = v0;
      merged_.pen_down = pen_down;
      merged_.path = path;
    } else {
      merged_.corners.push_back(merged_.to);
    }
    merged_.to = end;
    merged_.v1 = v1;
    merged_.seconds += seconds;
    if (merged_.seconds >= limits_.min_move_s) flush();
  }

  // Emits the move being merged, if any (end of a run, pen change, end of plan).
  void flush() {
    if (!open_) return;
    open_ = false;
    long long target[2];
    motor_steps(merged_.to, limits_.steps_per_mm, target);
    const long long ds[2] = {target[0] - plan_.end_steps[0], target[1] - plan_.end_steps[1]};
    const double seconds = merged_.seconds + pending_s_;
    if (ds[0] == 0 && ds[1] == 0) {  // shorter than a step: its time goes to the next move
      pending_s_ = seconds;
      return;
    }
    pending_s_ = 0;
    double v0 = merged_.v0, v1 = merged_.v1;
    if (v0 + v1 <= 1e-9) v0 = v1 = 1;  // rest to rest in one move: an even pace
    if (syntax_ == MoveSyntax::sm)
      sm_phase(ds, seconds, v0, v1, merged_.pen_down, merged_.path);
    else
      lm_phase(ds, seconds, v0, v1, merged_.pen_down, merged_.path);
    plan_.end_steps[0] = target[0];
    plan_.end_steps[1] = target[1];
  }

  void pen(bool down, int path) {
    flush();
    EbbMove m;
    m.kind = EbbMove::Kind::pen;
    m.pen_down = down;
    m.duration_ms = uint32_t(down ? limits_.pen_down_ms : limits_.pen_up_ms);
    m.path = path;
    plan_.seconds += m.duration_ms / 1000.0;
    plan_.moves.push_back(m);
    plan_.pen_down_at_end = down;
  }

 private:
  void lm_phase(const long long ds[2], double seconds, double v0, double v1, bool pen_down,
                int path) {
    const machine::EbbLm lm = machine::ebb_lm(ds, seconds, v0, v1);
    EbbMove m;
    m.pen_down = pen_down;
    m.path = path;
    m.ticks = lm.ticks;
    for (int k = 0; k < 2; ++k) {
      m.steps[k] = lm.steps[k];
      m.rate[k] = lm.rate[k];
      m.accel[k] = lm.accel[k];
    }
    plan_.seconds += m.ticks / kIsrHz;
    plan_.moves.push_back(m);
  }

  // SM moves have a constant rate: accelerating phases are cut into pieces of sm_chunk_s, each
  // at its own mean speed.
  void sm_phase(const long long ds[2], double seconds, double v0, double v1, bool pen_down,
                int path) {
    const int pieces =
        v0 == v1 ? 1 : std::max(1, int(std::ceil(seconds / std::max(1e-3, limits_.sm_chunk_s))));
    long long done[2] = {0, 0};
    double carry_ms = 0;
    for (int i = 1; i <= pieces; ++i) {
      // Fraction of the distance covered after time fraction f at linearly changing speed.
      const double f = double(i) / pieces;
      const double frac = (v0 * f + 0.5 * (v1 - v0) * f * f) / (0.5 * (v0 + v1));
      EbbMove m;
      m.pen_down = pen_down;
      m.path = path;
      for (int k = 0; k < 2; ++k) {
        const long long upto = std::llround(double(ds[k]) * std::min(1.0, frac));
        m.steps[k] = int32_t((i == pieces ? ds[k] : upto) - done[k]);
        done[k] += m.steps[k];
      }
      carry_ms += seconds * 1000.0 / pieces;
      if (m.steps[0] == 0 && m.steps[1] == 0) continue;
      // At most 25,000 steps/s (the firmware refuses faster SM moves).
      const double fastest = double(std::max(std::llabs(m.steps[0]), std::llabs(m.steps[1])));
      const double ms = std::max({1.0, std::round(carry_ms), std::ceil(fastest / 25.0)});
      m.duration_ms = uint32_t(ms);
      m.ticks = m.duration_ms * 25;
      carry_ms = 0;
      plan_.seconds += ms / 1000.0;
      plan_.moves.push_back(m);
    }
  }

  // The merged move's chord from..end passes within merge_tolerance of every corner on it.
  bool fits_chord(Vec2 end) const {
    const Vec2 d = end - merged_.from;
    const double len = std::sqrt(dot(d, d));
    auto off = [&](Vec2 q) {
      const Vec2 w = q - merged_.from;
      return len < 1e-12 ? std::sqrt(dot(w, w)) : std::fabs(cross(d, w)) / len;
    };
    if (off(merged_.to) > limits_.merge_tolerance) return false;
    for (const Vec2& q : merged_.corners)
      if (off(q) > limits_.merge_tolerance) return false;
    return true;
  }

  struct Merged {
    Vec2 from, to;
    std::vector<Vec2> corners;  // phase ends passed on the way (segment vertices among them)
    double v0 = 0, v1 = 0, seconds = 0;
    bool pen_down = false;
    int path = -1;
  };

  const EbbLimits& limits_;
  MoveSyntax syntax_;
  EbbPlan& plan_;
  bool open_ = false;
  Merged merged_;
  double pending_s_ = 0;
};

// Plans one run of connected segments (one pen state) from rest to rest.
void plan_run(std::vector<Segment>& segs, const SpeedLimits& lim, const EbbLimits& limits,
              bool pen_down, int path, Emitter& out) {
  if (segs.empty()) return;
  const double a = lim.acceleration;
  const size_t n = segs.size();
  for (Segment& s : segs) {
    // A motor's speed is v * |ux +- uy| * steps_per_mm; keep both under kMaxStepHz.
    const double worst = std::max(std::fabs(s.unit.x + s.unit.y), std::fabs(s.unit.x - s.unit.y));
    s.v_max = std::min(lim.speed, kMaxStepHz / (limits.steps_per_mm * std::max(worst, 1e-9)));
  }
  std::vector<double> v(n + 1, 0.0);  // speed at each vertex
  for (size_t i = 1; i < n; ++i)
    v[i] = std::min({segs[i - 1].v_max, segs[i].v_max,
                     junction_speed(segs[i - 1].unit, segs[i].unit, a, limits.junction_deviation)});
  for (size_t i = n; i-- > 0;)
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2 * a * segs[i].length));
  for (size_t i = 0; i < n; ++i)
    v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2 * a * segs[i].length));
  for (size_t i = 0; i < n; ++i) {
    const Segment& s = segs[i];
    const double v0 = v[i], v1 = v[i + 1], L = s.length;
    double vp = s.v_max;
    double d_acc = (vp * vp - v0 * v0) / (2 * a), d_dec = (vp * vp - v1 * v1) / (2 * a);
    if (d_acc + d_dec > L) {  // triangle
      vp = std::sqrt((2 * a * L + v0 * v0 + v1 * v1) / 2);
      vp = std::max({vp, v0, v1});
      d_acc = std::clamp((vp * vp - v0 * v0) / (2 * a), 0.0, L);
      d_dec = std::clamp(L - d_acc, 0.0, L);
    }
    const double d_cruise = std::max(0.0, L - d_acc - d_dec);
    out.phase(s, 0, d_acc, v0, vp, pen_down, path);
    out.phase(s, d_acc, d_acc + d_cruise, vp, vp, pen_down, path);
    out.phase(s, d_acc + d_cruise, L, vp, v1, pen_down, path);
  }
  out.flush();
  segs.clear();
}

void add_segment(std::vector<Segment>& segs, Vec2 from, Vec2 to) {
  const Vec2 d = to - from;
  const double len = std::sqrt(dot(d, d));
  if (len < 1e-9) return;
  segs.push_back({from, to, len, d * (1 / len)});
}

}  // namespace

void motor_steps(Vec2 mm, double steps_per_mm, long long out[2]) {
  out[0] = std::llround((mm.x + mm.y) * steps_per_mm);
  out[1] = std::llround((mm.x - mm.y) * steps_per_mm);
}

EbbPlan plan_ebb_motion(const std::vector<PlanPath>& paths, const EbbLimits& limits,
                        MoveSyntax syntax, const long long start[2]) {
  EbbPlan plan;
  plan.end_steps[0] = start[0];
  plan.end_steps[1] = start[1];
  Emitter out(limits, syntax, plan);
  // Where the pen is, in mm (the inverse of motor_steps).
  Vec2 at{double(start[0] + start[1]) / (2 * limits.steps_per_mm),
          double(start[0] - start[1]) / (2 * limits.steps_per_mm)};
  bool down = false;
  std::vector<Segment> segs;
  for (size_t p = 0; p < paths.size(); ++p) {
    const PlanPath& path = paths[p];
    for (const Vec2& q : path.points)
      if (!std::isfinite(q.x) || !std::isfinite(q.y))
        throw InputError("", "path " + std::to_string(p), "finite coordinates");
    if (path.points.empty()) continue;
    if (path.points.front() != at) {
      if (down) out.pen(false, int(p));
      down = false;
      add_segment(segs, at, path.points.front());
      plan_run(segs, limits.pen_up, limits, false, int(p), out);
      at = path.points.front();
    }
    if (path.pen_down != down) out.pen(path.pen_down, int(p));
    down = path.pen_down;
    for (size_t i = 1; i < path.points.size(); ++i)
      add_segment(segs, path.points[i - 1], path.points[i]);
    plan_run(segs, down ? limits.pen_down : limits.pen_up, limits, down, int(p), out);
    at = path.points.back();
  }
  if (down) out.pen(false, -1);
  out.flush();
  return plan;
}

std::string move_command(const EbbMove& m, MoveSyntax syntax) {
  if (m.kind == EbbMove::Kind::motion && syntax == MoveSyntax::lm)
    return machine::ebb_lm_text(
        {{m.steps[0], m.steps[1]}, {m.rate[0], m.rate[1]}, {m.accel[0], m.accel[1]}, m.ticks});
  char buf[64];
  if (m.kind == EbbMove::Kind::pen)
    std::snprintf(buf, sizeof buf, "SP,%d,%u", m.pen_down ? 0 : 1, m.duration_ms);
  else
    std::snprintf(buf, sizeof buf, "SM,%u,%d,%d", m.duration_ms, m.steps[0], m.steps[1]);
  return buf;
}

EbbJob ebb_job(const EbbPlan& plan, const std::vector<std::string>& setup, MoveSyntax syntax,
               const long long start[2]) {
  EbbJob job;
  std::array<long long, 2> at{start[0], start[1]};
  bool down = false;
  for (const std::string& l : setup) {
    job.lines.push_back(l);
    job.end_steps.push_back(at);
    job.pen_down.push_back(false);
  }
  for (const EbbMove& m : plan.moves) {
    job.lines.push_back(move_command(m, syntax));
    if (m.kind == EbbMove::Kind::pen) {
      down = m.pen_down;
    } else {
      at[0] += m.steps[0];
      at[1] += m.steps[1];
    }
    job.end_steps.push_back(at);
    job.pen_down.push_back(down);
  }
  return job;
}

namespace {

Vec2 mm_of(const long long steps[2], double spm) {
  return {double(steps[0] + steps[1]) / (2 * spm), double(steps[0] - steps[1]) / (2 * spm)};
}

// The commands of a plan from `from` (steps) along `path`; the plan's closing pen lift dropped.
void append_plan(std::vector<std::string>& out, const PlanPath& path, const long long from[2],
                 const EbbLimits& limits, MoveSyntax syntax) {
  EbbPlan p = plan_ebb_motion({path}, limits, syntax, from);
  if (!p.moves.empty() && p.moves.back().kind == EbbMove::Kind::pen && !p.moves.back().pen_down)
    p.moves.pop_back();
  for (const EbbMove& m : p.moves) out.push_back(move_command(m, syntax));
}

}  // namespace

EbbResume ebb_resume(const EbbJob& job, std::size_t first, const long long board[2],
                     const long long start[2], const EbbLimits& limits, MoveSyntax syntax) {
  EbbResume r;
  r.first_line = first;
  if (first >= job.lines.size()) return r;
  EbbLimits lim = limits;
  const long long* begin = first == 0 ? start : job.end_steps[first - 1].data();
  const long long* end = job.end_steps[first].data();
  const bool moves = begin[0] != end[0] || begin[1] != end[1];
  r.lines.push_back("SP,1," + std::to_string(limits.pen_up_ms));
  // On the line's own segment (collinear to within a step, strictly between its ends)?
  const double ax = double(end[0] - begin[0]), ay = double(end[1] - begin[1]);
  const double bx = double(board[0] - begin[0]), by = double(board[1] - begin[1]);
  const double len2 = ax * ax + ay * ay;
  const double along = len2 > 0 ? (ax * bx + ay * by) / len2 : 0;
  const double off = len2 > 0 ? std::fabs(ax * by - ay * bx) / std::sqrt(len2) : 1e9;
  if (moves && off <= 1.0 && along > 0 && along < 1) {
    // The rest of the line from where the board stopped; the pen goes down first if it draws.
    append_plan(r.lines,
                PlanPath{{mm_of(board, lim.steps_per_mm), mm_of(end, lim.steps_per_mm)},
                         job.pen_down[first],
                         -1},
                board, lim, syntax);
    r.first_line = first + 1;
    return r;
  }
  if (board[0] != begin[0] || board[1] != begin[1])
    append_plan(
        r.lines,
        PlanPath{{mm_of(board, lim.steps_per_mm), mm_of(begin, lim.steps_per_mm)}, false, -1},
        board, lim, syntax);
  // The pen as the line expects it: down while a drawing line runs (a pen line sets its own).
  const bool pen_line = job.lines[first].rfind("SP", 0) == 0;
  if (!pen_line && job.pen_down[first])
    r.lines.push_back("SP,0," + std::to_string(lim.pen_down_ms));
  return r;
}

std::vector<PlanPath> ebb_paths(const Plan& plan) {
  std::vector<PlanPath> out;
  out.reserve(plan.paths.size());
  for (const PenPath& p : plan.paths) {
    PlanPath q;
    q.pen_down = true;
    q.mark = p.mark;
    if (p.joined && !out.empty()) q.points.push_back(out.back().points.back());
    q.points.insert(q.points.end(), p.points.begin(), p.points.end());
    out.push_back(std::move(q));
  }
  return out;
}

}  // namespace burin::gcode::ebb
