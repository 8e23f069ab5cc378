// Growing one streamline (paper Section 6): midpoint integration, taper to zero and stop at
// d_test, stop 5% short of a barrier, at the bbox and when leaving the mask; keep the last
// known data through indeterminate space; discard streamlines of fewer than 5 points.
#include <algorithm>
#include <cmath>

#include "engine_internal.hpp"

namespace burin::core::engine {

namespace {
Vec2 perp(Vec2 v) {
  return {-v.y, v.x};
}
Vec2 aligned(Vec2 v, Vec2 ref) {
  return dot(v, ref) < 0 ? v * -1.0 : v;
}

// Largest t in [0, 1] with p + t (q - p) inside the box (p is inside).
double exit_param(Vec2 p, Vec2 q, const BBox& b) {
  double t = 1;
  const Vec2 d = q - p;
  if (q.x < b.x0) t = std::min(t, (b.x0 - p.x) / d.x);
  if (q.x > b.x1) t = std::min(t, (b.x1 - p.x) / d.x);
  if (q.y < b.y0) t = std::min(t, (b.y0 - p.y) / d.y);
  if (q.y > b.y1) t = std::min(t, (b.y1 - p.y) / d.y);
  return std::max(t, 0.0);
}

// sqrt of the squared length: std::hypot's overflow care costs a tenth of the run here.
double span(Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

constexpr std::uint8_t kSecondaryPerDeadCell = 4;  // queued at once; bounds the ring
constexpr std::size_t kMinPoints = 5;              // Section 6 minimum length test
// The midpoint rule drifts outwards on a circle by h^4 / 16 r^3 a step: 0.2 mm a turn at
// r = 4 mm with h = 2 mm, which spiralled the vortex disc's inner rings into their neighbours
// (docs/engine.md, "Curved streamlines"). Steps whose direction turns by more than this (radians,
// from p to the midpoint) take the RK4 step instead; straighter steps keep the midpoint rule's
// exact result.
constexpr double kCurvedStep = 0.01;
constexpr double kSnapReach = 8;  // d_sep: how far a grid seed looks for a streamline to align to
constexpr double kFineLattice = 0.25;  // d_sep: below this step rejected grid seeds stay put
constexpr int kSlideSteps = 4;         // tries of half d_sep each way along the field
}  // namespace

bool Engine::witnessed(Vec2 p, double radius) const {
  // All slots at once, branch-free: most seeds are tested against all of them anyway.
  const double r2 = radius * radius;
  bool near[kWitnesses];
  bool any = false;
  for (std::size_t k = 0; k < kWitnesses; ++k) {
    const double dx = witness_[k].x - p.x, dy = witness_[k].y - p.y;
    near[k] = dx * dx + dy * dy <= r2;
    any = any || near[k];
  }
  if (!any || barriers() == nullptr) return any;
  for (std::size_t k = 0; k < kWitnesses; ++k)
    if (near[k] && !barriers()->blocked(p, witness_[k])) return true;
  return false;
}

int Engine::self_gap(double spacing, double step) const {
  // A streamline ignores its own points closer than ~3 spacings along it, so it can still
  // notice itself when it comes back around (loops in vortex fields).
  // Clamped as a double: longer than any streamline's points, and no overflow for a huge spacing.
  const double steps = std::ceil(3 * spacing / step);
  return steps < double(1 << 30) ? static_cast<int>(steps) + 2 : (1 << 30);
}

// Grid vertices sit at lattice offsets from the streamlines already placed, not at d_sep: at
// 45 degrees with vertex spacing d_sep they are d_sep / 2^0.5 apart across the field, every
// other one is rejected and the marks end up 2^0.5 d_sep apart (ink 0.71; paper 8.2). So grid
// seeds of grid and line seeding move along the field's normal to a whole multiple of d_sep
// from the line through a streamline point w: a rejected seed to d_sep away from the point
// that rejected it, a passing one to the multiple nearest its distance from the nearest point
// within 8 d_sep (only d_sep itself, within 2 d_sep, where the spacing varies). Aligning to
// the next streamline alone left the gaps of 2 to 2.7 d_sep between streamlines of the
// coarse levels (5.66 mm apart at 45 degrees) empty. False where w lies ahead or behind (a
// tip), or where no position near the moved one along the field is inside the mask.
bool Engine::across(Vec2 p, Vec2 w, Vec2 dir, double dsep, Vec2& q) const {
  Vec2 n = perp(dir);
  double s = dot(p - w, n);
  if (s < 0) {
    n = n * -1.0;
    s = -s;
  }
  if (s < 0.5 * dsep) return false;
  const Vec2 moved = p + n * (std::max(1.0, std::round(s / dsep)) * dsep - s);
  // Moved out of the mask (p was near its edge): the same streamline starts a little further
  // along the field, towards the inside.
  for (int k = 0; k < 2 * kSlideSteps + 1; ++k) {
    const double along = (k % 2 == 0 ? 1 : -1) * ((k + 1) / 2) * (0.5 * dsep);
    q = moved + dir * along;
    if (shape_.bbox.contains(q) && mask_.strictly_inside(q) &&
        (barriers() == nullptr || !barriers()->blocked(p, q)))
      return true;
  }
  return false;
}

bool Engine::snap(Vec2& p, Known& k) const {
  Vec2 w, q;
  // Multiples of d_sep mean nothing where the spacing varies: there only the next streamline.
  const double reach = (plan_.constant_spacing ? kSnapReach : 2.0) * k.spacing;
  const double d = occupancy_.distance(p, 0, reach, -1, 0, 0, barriers(), &w);
  if (d >= reach || !across(p, w, k.dir, k.spacing, q)) return false;
  const FieldSample f = sampler_.sample(q);
  if (!f.valid || !f.dir_valid) return false;
  if (!occupancy_.at_least(q, (1 - kEpsilon) * f.spacing, barriers())) return false;
  p = q;
  k = {f.width, f.spacing, f.dir};
  return true;
}

EngineStatus Engine::try_seed(Vec2 p, const Known* data) {
  ++stats_.seeds_tried;
  // Cheap rejection first: a seed too close for the smallest spacing is too close for its own.
  // Seeds come in runs along their parent, so a point that rejected one of the last few
  // usually rejects this one too without a grid search (the very answer at_least would give).
  const double min_sep = (1 - kEpsilon) * plan_.min_spacing;
  if (data == nullptr && witnessed(p, Occupancy::at_least_radius(min_sep))) return EngineStatus::ok;
  if (!shape_.bbox.contains(p) || !mask_.strictly_inside(p)) return EngineStatus::ok;
  if (data == nullptr) {
    Vec2 w;
    if (!occupancy_.at_least(p, min_sep, barriers(), &w)) {
      witness_[witness_next_++ % kWitnesses] = w;
      // A lattice finer than a quarter of d_sep has a passing seed in every gap that can take
      // a streamline (the passing ones are aligned below): no need to move rejected ones.
      if (!snap_seed_ || plan_.step < kFineLattice * plan_.min_spacing) return EngineStatus::ok;
      snap_seed_ = false;  // one move per grid seed
      // The direction only, where the spacing is one number (a third of the grid mode's time
      // went to sampling these seeds in full).
      const FieldSample f =
          plan_.constant_spacing ? sampler_.sample_direction(p) : sampler_.sample(p);
      const double dsep = plan_.constant_spacing ? plan_.min_spacing : f.spacing;
      Vec2 q;
      if (!f.valid || !f.dir_valid || !across(p, w, f.dir, dsep, q)) return EngineStatus::ok;
      return try_seed(q, nullptr);
    }
  }
  Known k;
  if (data != nullptr) {
    k = *data;
  } else {
    const FieldSample s = sampler_.sample(p);
    if (!s.valid || !s.dir_valid) return EngineStatus::ok;  // indeterminate: discarded (6.5)
    k = {s.width, s.spacing, s.dir};
  }
  // ATLEASTTHISFARAWAY(p, (1 - eps) d_sep) (6.2.2); the same test as above if d_sep is the
  // smallest spacing.
  const double sep = (1 - kEpsilon) * k.spacing;
  if ((data != nullptr || sep != min_sep) && !occupancy_.at_least(p, sep, barriers()))
    return EngineStatus::ok;
  if (critical_count_ > 0 && near_critical_point(p, k.spacing)) return EngineStatus::ok;
  if (snap_seed_) snap(p, k);

  const std::int32_t line = next_line_++;
  const std::size_t occupancy_mark = occupancy_.size();
  const std::size_t secondary_mark = secondary_tail_;
  const std::size_t seed = origin_;
  points_[seed] = {p.x, p.y, k.width};
  spacing_[seed] = k.spacing;
  dirs_[seed] = k.dir;
  if (!occupancy_.insert(p, line, 0)) return EngineStatus::too_many_points;
  std::size_t forward = 0, backward = 0;
  curved_ = false;
  end_taper_[0] = end_taper_[1] = 0;
  closed_ = false;
  EngineStatus st = trace(+1, k, line, forward);
  // A loop closed on its seed has no backward half: it would start inside its own end.
  if (st == EngineStatus::ok && !closed_) st = trace(-1, k, line, backward);
  if (st != EngineStatus::ok) return st;
  note_range(seed - backward, seed + forward);  // a discarded streamline used its slots too

  if (forward + backward + 1 < kMinPoints) {
    occupancy_.roll_back_to(occupancy_mark);
    for (std::size_t i = secondary_mark; i < secondary_tail_; ++i)
      --secondary_per_cell_[field_cell(secondary_[i % plan_.secondary_capacity].p)];
    secondary_tail_ = secondary_mark;
    return EngineStatus::ok;
  }
  ++stats_.streamlines;
  if (data != nullptr) ++stats_.secondary_streamlines;
  const std::size_t lo = seed - backward, hi = seed + forward;
  // Candidates first: emitting moves the points to slot in arc points.
  if (options_.seeding == Seeding::neighbour) push_neighbour_candidates(lo, hi);
  st = emit(lo, hi);
  return st;
}

EngineStatus Engine::trace(int sign, const Known& seed, std::int32_t line, std::size_t& added) {
  // A centre's innermost ring takes the finer step its seed asks for (critical.cpp).
  const double h = ring_step_ > 0 ? ring_step_ : plan_.step;
  const BBox& box = shape_.bbox;
  const SegmentGrid* walls = barriers();
  const std::size_t origin = origin_;
  // Slots left in this direction: the whole buffer's limit, or the carved window's if nearer.
  const std::size_t room = std::min(plan_.line_capacity, sign > 0 ? top_ - origin : origin);
  Vec2 p{points_[origin].x, points_[origin].y};
  Known k = seed;
  Vec2 dir = seed.dir * static_cast<double>(sign);
  k.dir = dir;
  double d_prev = k.spacing;  // the seed passed its d_sep test
  const Vec2 seed_p = p;
  double along = 0;  // arc length traced
  int inside = 1;    // seeds start inside the mask
  for (;;) {
    if (added >= room) return EngineStatus::streamline_too_long;
    // Midpoint rule: direction at p + h/2 v(p), sign kept consistent with the last step.
    // A midpoint behind a barrier would sample the far side's field: use v(p) there.
    const Vec2 pmid = p + dir * (0.5 * h);
    const FieldSample mid = sampler_.sample_direction(pmid);
    Vec2 dmid = mid.valid && mid.dir_valid ? aligned(mid.dir, dir) : dir;
    if (walls != nullptr && walls->blocked(p, pmid)) dmid = dir;
    Vec2 q = p + dmid * h;
    if (const Vec2 turn = dmid - dir; dot(turn, turn) > kCurvedStep * kCurvedStep) {
      q = rk4_step(p, dir, dmid, q, h);
      curved_ = true;
    }
    bool last = false;
    if (!box.contains(q)) {
      q = p + (q - p) * exit_param(p, q, box);
      q = {std::clamp(q.x, box.x0, box.x1), std::clamp(q.y, box.y0, box.y1)};  // rounding
      last = true;
    }
    if (walls != nullptr) {
      std::uint32_t hit = 0;
      const double t = walls->first_hit_where(p, q, hit, [](std::uint32_t) { return true; });
      if (t >= 0) {  // stop 5% short of the barrier, so the last point is on our side
        q = p + (q - p) * (0.95 * t);
        last = true;
        if (barrier_tapers_ != nullptr) end_taper_[sign > 0 ? 0 : 1] = barrier_tapers_[hit];
      }
    }
    if (span(p, q) < 1e-9 * h) return EngineStatus::ok;

    const FieldSample s = sampler_.sample(q);
    if (s.valid) {
      k.width = s.width;
      k.spacing = s.spacing;
    }
    k.dir = s.valid && s.dir_valid ? aligned(s.dir, dmid) : dmid;
    const double dsep = k.spacing, dtest = 0.5 * dsep;
    const std::int32_t index = static_cast<std::int32_t>(sign * static_cast<int>(added + 1));
    along += span(p, q);
    // Coming back to the seed along the seed's own line (a loop about a centre): the loop
    // closes exactly on the seed, at full width, instead of tapering d_test short of it (a gap
    // of d_sep/2 with a tapered end) or overlapping it. Its own points do not stop it there;
    // other streamlines still do.
    const Loop loop = sign > 0 ? closing(p, q, along, dsep) : Loop::no;
    const double d = occupancy_.distance(q, 0, dsep, line, index,
                                         loop == Loop::no ? self_gap(dsep, h) : (1 << 30), walls);
    if (loop == Loop::closes && d > dtest) {
      q = seed_p;
      last = true;
      closed_ = true;
    }
    double factor = std::clamp((d - dtest) / (dsep - dtest), 0.0, 1.0);
    if (d <= dtest) {
      // The tip: where the distance falls to d_test along p->q (linear estimate).
      const double t = d_prev > d ? std::clamp((d_prev - dtest) / (d_prev - d), 0.0, 1.0) : 0.0;
      q = p + (q - p) * t;
      factor = 0;
      last = true;
      if (span(p, q) < 1e-9 * h) {
        points_[sign > 0 ? origin + added : origin - added].width = 0;  // taper what we have
        return EngineStatus::ok;
      }
    }
    if (mask_.has_mask()) {
      inside = mask_.walk(p, q, inside, [](double, bool) {});
      if (inside == -2) return EngineStatus::mask_too_complex;
      if (inside == 0) last = true;  // left the mask: the clip cuts this step
    }
    const std::size_t slot = sign > 0 ? origin + (added + 1) : origin - (added + 1);
    points_[slot] = {q.x, q.y, closed_ ? points_[origin].width : k.width * factor};
    spacing_[slot] = dsep;
    dirs_[slot] = k.dir;
    if (!occupancy_.insert(q, line, index)) return EngineStatus::too_many_points;
    ++added;
    if (walls != nullptr) add_secondary_candidates(q, k);
    if (last) return EngineStatus::ok;
    p = q;
    dir = k.dir;
    d_prev = d;
  }
}

// Whether the forward step p -> q returns to the seed: after more than 4 d_sep of arc (beyond
// the self gap of ~3 spacings), heading within 45 degrees of the seed's direction. `closes`:
// the step passes within d_sep / 4 of the seed (q becomes the seed, a kink of at most that);
// `near`: the seed lies ahead of q, within 60 degrees of the heading and d_sep + a step.
Engine::Loop Engine::closing(Vec2 p, Vec2 q, double along, double dsep) const {
  if (critical_count_ == 0 || along <= 4 * dsep) return Loop::no;
  const Vec2 s{points_[origin_].x, points_[origin_].y};
  const Vec2 step = q - p;
  const double len = span(p, q);
  if (!(len > 0) || dot(step, dirs_[origin_]) < 0.7071 * len) return Loop::no;
  const double t = dot(s - p, step) / (len * len);
  if (t > 0 && t <= 1 && std::fabs(cross(step, s - p)) <= 0.25 * dsep * len) return Loop::closes;
  const double ahead = dot(s - q, step), reach = span(q, s);
  return ahead >= 0.5 * reach * len && reach <= dsep + plan_.step ? Loop::near : Loop::no;
}

Vec2 Engine::rk4_step(Vec2 p, Vec2 k1, Vec2 k2, Vec2 q_mid, double h) const {
  // Classic RK4 with k1, k2 the midpoint rule's samples. Its result is kept only where every
  // sample is valid and in view of p (a barrier between would mix in the far side's field).
  const SegmentGrid* walls = barriers();
  const Vec2 p3 = p + k2 * (0.5 * h);
  const FieldSample s3 = sampler_.sample_direction(p3);
  if (!s3.valid || !s3.dir_valid) return q_mid;
  const Vec2 k3 = aligned(s3.dir, k2);
  const Vec2 p4 = p + k3 * h;
  const FieldSample s4 = sampler_.sample_direction(p4);
  if (!s4.valid || !s4.dir_valid) return q_mid;
  const Vec2 k4 = aligned(s4.dir, k3);
  if (walls != nullptr && (walls->blocked(p, p3) || walls->blocked(p, p4))) return q_mid;
  return p + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6);
}

void Engine::add_secondary_candidates(Vec2 q, const Known& k) {
  // 6.5: d_sep to the left and right; a candidate in a dead cell that the barriers do not hide
  // from q becomes a tentative secondary seed carrying this streamline's data.
  const Vec2 n = perp(k.dir);
  for (int side = -1; side <= 1; side += 2) {
    const Vec2 c = q + n * (side * k.spacing);
    if (!shape_.bbox.contains(c) || !sampler_.dead_at(c)) continue;
    const std::size_t cell = field_cell(c);
    if (secondary_per_cell_[cell] >= kSecondaryPerDeadCell) continue;
    // Queued seeds never exceed 4 per dead cell, so the ring cannot overflow; checked anyway.
    if (secondary_tail_ - secondary_head_ >= plan_.secondary_capacity) continue;
    if (barrier_grid_.blocked(q, c)) continue;
    ++secondary_per_cell_[cell];
    secondary_[secondary_tail_++ % plan_.secondary_capacity] = {c, k};
    peak_secondary_ = std::max(peak_secondary_, secondary_tail_ - secondary_head_);
  }
}

}  // namespace burin::core::engine
