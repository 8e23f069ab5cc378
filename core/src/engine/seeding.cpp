// Where streamlines start: the paper's coarse-to-fine grid queue and secondary queue (6, 6.5),
// its line-based stopgap (8.2), and neighbour seeding (Jobard-Lefer 1997) on top of both; grid
// and line seeding add a gap fill beside every stored point (next_gap_seed).
#include <algorithm>
#include <cmath>

#include "engine_internal.hpp"

namespace burin::core::engine {

namespace {
Vec2 perp(Vec2 v) {
  return {-v.y, v.x};
}
}  // namespace

void GridSeeds::init(const BBox& box, double step) {
  box_ = box;
  step_ = step;
  const double extent = std::max(box.width(), box.height());
  level_ = 0;
  while (level_ < 40 && step * std::ldexp(1.0, level_) < extent) ++level_;
  coarsest_ = true;
  done_ = false;
  start_level();
}

void GridSeeds::start_level() {
  const double c = cell_ = step_ * std::ldexp(1.0, level_);
  ni_ = static_cast<long>(std::floor(box_.width() / c + 1e-9)) + 1;
  nj_ = static_cast<long>(std::floor(box_.height() / c + 1e-9)) + 1;
  i_ = 0;
  j_ = 0;
}

bool GridSeeds::next(Vec2& p) {
  while (!done_) {
    if (j_ >= nj_) {
      if (level_ == 0) {
        done_ = true;
        return false;
      }
      --level_;
      coarsest_ = false;
      start_level();
      continue;
    }
    const long i = i_, j = j_;
    if (++i_ >= ni_) {
      i_ = 0;
      ++j_;
    }
    if (!coarsest_ && i % 2 == 0 && j % 2 == 0) continue;  // a coarser level had it
    p = {box_.x0 + static_cast<double>(i) * cell_, box_.y0 + static_cast<double>(j) * cell_};
    return true;
  }
  return false;
}

void Engine::build_line_seeds() {
  // Walk perpendicular to the field from the bbox centre, one local spacing per step, in both
  // directions; seeds alternate sides outward from the centre.
  const BBox& b = shape_.bbox;
  const Vec2 centre{0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1)};
  const FieldSample s0 = sampler_.sample(centre);
  if (!s0.valid || !s0.dir_valid) return;
  if (line_seeds_.push_back(centre) != FixedStatus::ok) return;
  Vec2 pos[2] = {centre, centre};
  Vec2 normal[2] = {perp(s0.dir), perp(s0.dir) * -1.0};
  double spacing[2] = {s0.spacing, s0.spacing};
  bool alive[2] = {true, true};
  while ((alive[0] || alive[1]) && line_seeds_.size() + 1 < line_seeds_.capacity()) {
    for (int side = 0; side < 2; ++side) {
      if (!alive[side]) continue;
      // One spacing *at the new seed*, as beside() places neighbour candidates: a step of the
      // last seed's spacing puts every seed walking into wider spacing too close to pass its
      // own d_sep test, and each rejected one left a gap of two spacings (Fig. 33 gradient
      // square, spacing CV 0.29).
      const Vec2 q = beside(pos[side], normal[side], spacing[side], 1);
      if (!b.contains(q)) {
        alive[side] = false;
        continue;
      }
      const FieldSample s = sampler_.sample(q);
      if (s.valid) spacing[side] = s.spacing;
      if (s.valid && s.dir_valid) {
        Vec2 n = perp(s.dir);
        if (dot(n, normal[side]) < 0) n = n * -1.0;
        normal[side] = n;
      }
      pos[side] = q;
      line_seeds_.push_back(q);  // room for both sides was checked above
    }
  }
}

bool Engine::next_seed(Vec2& p, const Known*& data) {
  data = nullptr;
  snap_seed_ = false;
  ring_step_ = 0;
  // Around the field's critical points first, all of them, in every seeding (critical.cpp):
  // the marks there start where they can close or converge cleanly, and the rest grows from them.
  if (next_critical_seed(p)) return true;
  if (options_.seeding == Seeding::neighbour) {
    Candidate c;
    if (neighbours_.pop_front(c) == FixedStatus::ok) {
      p = {c.x, c.y};
      return true;
    }
    if (!centre_tried_) {
      centre_tried_ = true;
      const BBox& b = shape_.bbox;
      p = {0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1)};
      return true;
    }
  }
  if (line_seed_head_ < line_seeds_.size()) {
    p = line_seeds_[line_seed_head_++];
    return true;
  }
  if (options_.seeding != Seeding::neighbour && next_gap_seed(p)) return true;
  if (grid_seeds_.next(p)) {
    snap_seed_ = options_.seeding != Seeding::neighbour;
    return true;
  }
  if (secondary_head_ < secondary_tail_) {
    // A ring: the slot may be refilled while this seed grows, so it is copied out.
    popped_secondary_ = secondary_[secondary_head_++ % plan_.secondary_capacity];
    --secondary_per_cell_[field_cell(popped_secondary_.p)];
    p = popped_secondary_.p;
    data = &popped_secondary_.data;
    return true;
  }
  return options_.seeding != Seeding::neighbour && next_gap_seed(p);
}

Vec2 Engine::beside(Vec2 p, Vec2 n, double spacing, int side) const {
  // At exactly the spacing *at the candidate* along the normal, so the candidate passes its
  // own d_sep test (a fixed point; two rounds suffice for smooth spacing fields).
  double d = spacing;
  if (!plan_.constant_spacing)
    for (int round = 0; round < 2; ++round) {
      const FieldSample s = sampler_.sample_scalars(p + n * (side * d));
      if (s.valid) d = s.spacing;
    }
  return p + n * (side * d);
}

bool Engine::in_view(Vec2 p, Vec2 c) const {
  return shape_.bbox.contains(c) && (barriers() == nullptr || !barriers()->blocked(p, c));
}

// Grid and line seeds align to one streamline each; where streamlines curve and diverge, two
// groups started from different seeds meet with a gap of 1 to 2 d_sep between them that no
// grid vertex fits (property test ink 0.87). Neighbour seeding has no such gaps because it
// offers d_sep beside every point: so grid and line seeding do the same over every stored point
// in pool order, before each grid seed (so one grid seed's streamline grows its neighbours
// before the next vertex is tried) and after the secondary queue. The occupancy pool is the
// queue, so no memory is added; two candidates are held at a time. (Run only after all grid
// seeds, it left grid at 0.873; beside every other point only, grid fell to 0.855.)
bool Engine::next_gap_seed(Vec2& p) {
  while (gap_pending_count_ == 0) {
    if (gap_point_ >= occupancy_.size()) return false;
    const Vec2 q = occupancy_.point(gap_point_++);
    const FieldSample f =
        plan_.constant_spacing ? sampler_.sample_direction(q) : sampler_.sample(q);
    if (!f.valid || !f.dir_valid) continue;
    const double spacing = plan_.constant_spacing ? plan_.min_spacing : f.spacing;
    const Vec2 n = perp(f.dir);
    // The mask test is try_seed's, after its cheap test against recent rejections (most of
    // these candidates land on a streamline's neighbour and are rejected there).
    for (int side = 1; side >= -1; side -= 2)
      if (const Vec2 c = beside(q, n, spacing, side); in_view(q, c))
        gap_pending_[gap_pending_count_++] = c;
  }
  p = gap_pending_[--gap_pending_count_];
  return true;
}

void Engine::push_neighbour_candidates(std::size_t lo, std::size_t hi) {
  const std::size_t seed = origin_;
  auto push = [&](std::size_t i) {
    const Vec2 p{points_[i].x, points_[i].y};
    const Vec2 n = perp(dirs_[i]);
    for (int side = -1; side <= 1; side += 2) {
      const Vec2 c = beside(p, n, spacing_[i], side);
      if (!in_view(p, c) || !mask_.strictly_inside(c)) continue;
      // A full ring drops the candidate (counted): the grid seeds that follow the neighbour
      // queue visit every gap it would have filled, so the cost is seeding order, not cover.
      const Candidate cand{static_cast<float>(c.x), static_cast<float>(c.y)};
      if (neighbours_.push_back(cand) != FixedStatus::ok) ++stats_.neighbours_dropped;
    }
  };
  // Outward from the seed, alternating ends, so the middle of the parent is used first.
  const std::size_t reach = std::max(seed - lo, hi - seed);
  for (std::size_t k = 0; k <= reach; ++k) {
    if (seed + k <= hi) push(seed + k);
    if (k > 0 && k <= seed - lo) push(seed - k);
  }
}

}  // namespace burin::core::engine
