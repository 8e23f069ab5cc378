// The engine's working state, shared by its translation units (layout, tracing, seeding,
// clipping). Everything here lives in the caller's arena; nothing owns heap memory.
#pragma once
#include <cstddef>
#include <cstdint>

#include "arena.hpp"
#include "burin/base/fixed_ring.hpp"
#include "burin/base/fixed_vector.hpp"
#include "burin/core/engine.hpp"
#include "field_sampler.hpp"
#include "mask_test.hpp"
#include "occupancy.hpp"
#include "segment_grid.hpp"

namespace burin::core::engine {

// Capacities and sizes derived from the shape alone, before any memory exists.
struct Plan {
  double step = 0;                          // mm
  double min_spacing = 0, max_spacing = 0;  // mm
  bool constant_spacing = false;
  std::size_t cells = 0;             // field cells
  std::size_t barrier_segments = 0;  // non-degenerate barrier segments
  std::size_t barrier_entries = 0;   // collider bin entries, upper bound
  bool tapers = false;               // a stopping barrier tapers the marks ending on it
  std::size_t field_segments = 0;    // segments of barriers that only split fields
  std::size_t field_entries = 0;     // their bin entries, upper bound
  std::size_t mask_entries = 0;      // mask bin entries, upper bound
  std::size_t point_capacity = 0;    // occupancy points (all streamlines)
  std::size_t run_capacity = 0;      // occupancy runs
  std::size_t line_capacity = 0;     // points per streamline direction
  // The streamline buffer's slots [line_lo, line_hi] that are carved, of [0, 2 line_capacity]
  // with the seed at line_capacity: all of them unless EngineSizes caps them.
  std::size_t line_lo = 0, line_hi = 0;
  std::size_t neighbour_capacity = 0;  // neighbour candidates queued at once (a ring)
  std::size_t line_seed_capacity = 0;
  std::size_t secondary_capacity = 0;
};

// The point a fraction t along a -> b (position and width).
inline MarkPoint lerp_point(const MarkPoint& a, const MarkPoint& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.width + (b.width - a.width) * t};
}

// Data a streamline carries where the field is indeterminate (6.5); stored with secondary seeds.
struct Known {
  double width = 0;    // mm
  double spacing = 0;  // mm
  Vec2 dir;            // unit, signed along the streamline
};

struct SecondarySeed {
  Vec2 p;
  Known data;
};

struct Candidate {  // neighbour seed (float keeps the queue small; 0.1 um at 1 m)
  float x, y;
};

// Coarse-to-fine seed grids (Section 6, after Suggestive Hatching): level k has vertex spacing
// step * 2^k; each finer level skips the vertices the coarser ones already gave.
class GridSeeds {
 public:
  void init(const BBox& box, double step);
  bool next(Vec2& p);

 private:
  BBox box_;
  double step_ = 1, cell_ = 1;  // mm: finest spacing, this level's spacing
  int level_ = 0;
  long i_ = 0, j_ = 0, ni_ = 0, nj_ = 0;
  bool coarsest_ = true, done_ = false;
  void start_level();
};

// A critical point of the direction field (critical.cpp): where it is, its winding (twice its
// Poincare index: the deviator's turns around a loop about it) and what it looks like.
enum class CriticalKind : std::uint8_t { other, centre, source, saddle };
struct CriticalPoint {
  Vec2 p;
  int winding = 0;
  CriticalKind kind = CriticalKind::other;
};

class Engine {
 public:
  Engine(const ShapeView& shape, const EngineOptions& options, const Plan& plan)
      : shape_(shape), options_(options), plan_(plan) {}
  void set_geometry();
  void carve(Carver& carver);
  // False when the bins carved for the curves are too small (sizes capped below the shape's).
  bool build();
  EngineStatus run(const MarkSink& sink);
  // The run's counters with the high-water marks of its fixed-capacity structures.
  EngineRun stats() const;

 private:
  // seeding.cpp
  bool next_seed(Vec2& p, const Known*& data);
  void build_line_seeds();
  void push_neighbour_candidates(std::size_t lo, std::size_t hi);
  // The candidate d_sep (the spacing at the candidate) along side * n from stored point p.
  Vec2 beside(Vec2 p, Vec2 n, double spacing, int side) const;
  bool in_view(Vec2 p, Vec2 c) const;  // c inside the bbox and not behind a barrier from p
  // Gap fill of grid and line seeding: candidates beside every stored point, in pool order.
  bool next_gap_seed(Vec2& p);
  // critical.cpp
  void find_critical_points();
  double vanishing_point(int c, int r, Vec2& p) const;
  CriticalKind classify(const CriticalPoint& cp) const;
  bool next_critical_seed(Vec2& p);
  bool near_critical_point(Vec2 p, double spacing) const;
  // trace.cpp
  EngineStatus try_seed(Vec2 p, const Known* data);
  EngineStatus trace(int sign, const Known& seed, std::int32_t line, std::size_t& added);
  void add_secondary_candidates(Vec2 q, const Known& k);
  enum class Loop { no, near, closes };
  Loop closing(Vec2 p, Vec2 q, double along, double dsep) const;
  // RK4 from p with the midpoint rule's two direction samples; q_mid if it cannot be used.
  Vec2 rk4_step(Vec2 p, Vec2 k1, Vec2 k2, Vec2 q_mid, double h) const;
  int self_gap(double spacing, double step) const;
  // Moves a passing grid seed (and its data) to a whole multiple of d_sep from the nearest
  // streamline within reach (trace.cpp); false, both unchanged, where that would not pass.
  bool snap(Vec2& p, Known& k) const;
  // p moved along the normal of dir to dsep from the line through w; false if not usable.
  bool across(Vec2 p, Vec2 w, Vec2 dir, double dsep, Vec2& q) const;
  // True if a recent rejection witness lies within `radius` of p, unhidden by barriers.
  bool witnessed(Vec2 p, double radius) const;
  // clip.cpp
  EngineStatus emit(std::size_t lo, std::size_t hi);  // reorders points_ (arc points)
  bool arc_point(std::size_t i, std::size_t j, MarkPoint& out) const;
  bool refine_arcs(std::size_t& lo, std::size_t& hi);
  // Slots the points gen(i, out) returns (0 to 2) in between points i and i + 1, in place;
  // false (nothing changed) where the buffer has no room.
  template <class Gen>
  bool slot_in(std::size_t& lo, std::size_t& hi, Gen&& gen);
  // Where a width-splitting barrier crosses step i -> i + 1: the width's jump, two points.
  int width_jump(std::size_t i, MarkPoint out[2]) const;
  // Widths scaled to 0 over end_taper_ mm at the ends that stopped on a tapering barrier.
  void taper_ends(std::size_t lo, std::size_t hi);
  void emit_range(std::size_t first, std::size_t last);
  // The piece [first, last] as it goes out: faded by the opacity field when there is one.
  void emit_view(std::size_t first, std::size_t last);
  void emit_mark(std::size_t first, std::size_t last);  // to the sink, as it is
  // chop.cpp: pieces cut into dashes by the choppiness and opacity fields.
  double grid_at(const GridValues& g, Vec2 p, double lo, double hi) const;
  template <class Dash>
  void chop_dashes(std::size_t first, std::size_t last, double total, Dash&& dash) const;
  // The stretch [a, b] (arc length from points_[first]) of the piece, through emit_view, or
  // straight to the sink when `faded`.
  void emit_between(std::size_t first, std::size_t last, double a, double b, bool faded);
  void emit_chopped(std::size_t first, std::size_t last);
  void emit_faded(std::size_t first, std::size_t last);

  const SegmentGrid* barriers() const {
    return plan_.barrier_segments > 0 ? &barrier_grid_ : nullptr;
  }
  const SegmentGrid* field_barriers() const {
    return plan_.field_segments > 0 ? &field_grid_ : nullptr;
  }
  std::size_t field_cell(Vec2 p) const;

  const ShapeView& shape_;
  const EngineOptions& options_;
  const Plan& plan_;
  const MarkSink* sink_ = nullptr;
  EngineRun stats_;

  FieldSampler sampler_;
  std::uint8_t* dead_ = nullptr;                // per field cell (only with barriers)
  std::uint8_t* secondary_per_cell_ = nullptr;  // secondary seeds placed in each dead cell
  Segment* barrier_segments_ = nullptr;
  SegmentGrid barrier_grid_;
  double* barrier_tapers_ = nullptr;  // per stopping segment: its barrier's taper (mm), or null
  // Barriers that do not stop streamlines: their segments, the fields each splits, their bins.
  Segment* field_segments_ = nullptr;
  std::uint8_t* field_bits_ = nullptr;
  SegmentGrid field_grid_;
  MaskTest mask_;
  Occupancy occupancy_;

  // The streamline in progress: slot origin_ is the seed, forward grows up, backward down; per
  // point the mark point (width already tapered), the spacing and the direction. Slot 0 is the
  // plan's line_lo, top_ its line_hi (origin_ and top_ are line_capacity and twice that when
  // the whole buffer is carved); the lowest and highest slots a streamline used, for EngineRun.
  MarkPoint* points_ = nullptr;
  double* spacing_ = nullptr;
  Vec2* dirs_ = nullptr;
  std::size_t origin_ = 0, top_ = 0;
  std::size_t lowest_ = SIZE_MAX, highest_ = 0;
  void note_range(std::size_t lo, std::size_t hi) {
    lowest_ = lo < lowest_ ? lo : lowest_;
    highest_ = hi > highest_ ? hi : highest_;
  }

  FixedRing<Candidate> neighbours_;
  FixedVector<Vec2> line_seeds_;
  std::size_t line_seed_head_ = 0;  // the next one to try
  SecondarySeed* secondary_ = nullptr;
  std::size_t secondary_head_ = 0, secondary_tail_ = 0;  // ring positions (mod capacity)
  std::size_t peak_secondary_ = 0;
  SecondarySeed popped_secondary_{};
  GridSeeds grid_seeds_;
  std::size_t gap_point_ = 0;  // the next occupancy pool slot the gap fill looks beside
  Vec2 gap_pending_[2];        // that point's candidates not yet tried
  int gap_pending_count_ = 0;
  bool centre_tried_ = false;
  // The critical points found (a fixed table: a field with more seeds the rest as before), the
  // one being seeded around and its next ray.
  static constexpr std::size_t kMaxCritical = 16;
  CriticalPoint critical_[kMaxCritical];
  std::size_t critical_count_ = 0, critical_next_ = 0;
  int critical_ray_ = 0;
  bool closed_ = false;     // the forward trace came back to its seed: the streamline is a loop
  double ring_step_ = 0;    // mm: the step of the seed in hand when it is a centre's ring, else 0
  bool snap_seed_ = false;  // the seed in hand is a grid seed of grid or line seeding
  bool curved_ = false;     // the streamline in progress took an RK4 step
  double end_taper_[2] = {0, 0};   // mm: taper of the barrier the forward, backward end met
  std::uint32_t chop_serial_ = 0;  // pieces chopped so far: the key of each one's break phases
  std::uint32_t fade_serial_ = 0;  // pieces faded so far: the key of each one's phase
  // Stored points that rejected the latest seeds (each stays in the occupancy grid: only
  // points newer than a rejection are ever rolled back).
  static constexpr std::size_t kWitnesses = 4;
  static constexpr double kNowhere = 1e150;  // an empty slot: far from everything, squares finite
  Vec2 witness_[kWitnesses] = {
      {kNowhere, kNowhere}, {kNowhere, kNowhere}, {kNowhere, kNowhere}, {kNowhere, kNowhere}};
  std::size_t witness_next_ = 0;
  std::int32_t next_line_ = 0;
};

// The per-point capacity bound used by make_plan (exposed for tests of the bound).
bool make_plan(const ShapeView& shape, const EngineOptions& options, Plan& plan);

}  // namespace burin::core::engine
