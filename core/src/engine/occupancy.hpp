// The occupancy grid (paper 6.2): points of finished streamlines binned in square cells.
// Consecutive points of one streamline inside one cell form a run, stored contiguously with the
// range of streamline positions it covers, so a distance query skips whole runs too close along
// its own streamline and scans the rest as a flat array, branch-free, instead of chasing one
// link per point. (Bounding boxes per run were tried: their unpredictable test cost more than
// the points it saved.) Each cell holds a singly linked list of
// runs, all in fixed pools. The streamline in progress is inserted as it grows (so it can
// avoid itself when it loops); a rejected streamline is rolled back, which is cheap because
// its points and runs are the newest in the pools and at the head of every list they joined.
#pragma once
#include <cstddef>
#include <cstdint>

#include "arena.hpp"
#include "burin/base/vec2.hpp"
#include "segment_grid.hpp"

namespace burin::core::engine {

constexpr double kEpsilon = 0.001;  // paper 6.2.2

// 8 bytes a run. Positions along the streamline are not stored: only the streamline in
// progress ever asks for them (the self-gap rule), and its points sit at the top of the pool in
// the tracer's order (seed 0, forward 1, 2, ..., then backward -1, -2, ...), so a slot's
// position follows from its offset in that line. A run never mixes forward and backward points,
// so its positions are monotone and its first and last slots give their range.
struct OccupancyRun {
  std::uint32_t first_count;  // first pool slot << 5 | (points - 1): [first, first + points)
  std::int32_t next;          // next run in the same cell, -1 ends the list
};

class Occupancy {
 public:
  // Paper 6.2 cell size: the smallest spacing, clamped so that the grid's smaller dimension
  // is >= 15 cells and its larger one <= 500 cells.
  static double cell_size(double width, double height, double min_spacing);
  void set_geometry(double x0, double y0, double width, double height, double min_spacing);
  // Every point may start its own run, so a plan gives runs the points' capacity unless a
  // measured size caps them.
  void carve(Carver& carver, std::size_t point_capacity, std::size_t run_capacity);
  // Slots are 27-bit in a run; make_plan never asks for more (too_many_points instead).
  static constexpr std::size_t kMaxPoints = (std::size_t(1) << 27) - 1;
  void clear();

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double cell() const { return w_; }
  std::size_t size() const { return used_; }
  Vec2 point(std::size_t i) const { return points_[i]; }  // pool slot i < size(), pool order
  std::size_t capacity() const { return capacity_; }
  std::size_t runs() const { return runs_used_; }
  std::size_t peak_points() const { return peak_points_; }  // high-water since clear()
  std::size_t peak_runs() const { return peak_runs_; }
  // Most points one line got in one direction (the seed not counted), since clear().
  std::size_t peak_line() const { return std::size_t(peak_line_); }

  // `index` must follow the tracer's order within a line (seed 0, then 1, 2, ..., then -1, -2,
  // ...) and line ids must never repeat. false: a pool full (or that order broken).
  bool insert(Vec2 p, std::int32_t line, std::int32_t index);
  void roll_back_to(std::size_t size);  // removes the newest points down to `size`

  // DISTTONEARESTSTREAMLINE: the distance from p to the nearest stored point, clamped to
  // [dmin, dmax]; points of `self_line` closer than `self_gap` positions to `self_index` and
  // points hidden behind a barrier are ignored. `witness`, if given, receives the point that
  // decided a result below dmax (unchanged otherwise).
  double distance(Vec2 p, double dmin, double dmax, std::int32_t self_line, std::int32_t self_index,
                  std::int32_t self_gap, const SegmentGrid* barriers,
                  Vec2* witness = nullptr) const;
  // ATLEASTTHISFARAWAY (6.2.2); on false, `witness` (if given) is a stored point that proves
  // it: one within at_least_radius(dmin) of p, not hidden by a barrier.
  bool at_least(Vec2 p, double dmin, const SegmentGrid* barriers, Vec2* witness = nullptr) const;
  static double at_least_radius(double dmin) { return (1 - kEpsilon) * dmin; }

 private:
  int column_of(double x) const;
  int row_of(double y) const;
  std::size_t cell_of(double x, double y) const;
  // Position along the current line of its pool slot i (i >= line_first_).
  std::int32_t index_of(std::size_t i) const {
    const auto o = static_cast<std::int32_t>(i - line_first_);
    return o <= forward_ ? o : forward_ - o;
  }
  double x0_ = 0, y0_ = 0, w_ = 1, inv_w_ = 1;
  int cols_ = 0, rows_ = 0, max_ring_ = 0;
  std::int32_t* head_ = nullptr;  // per cell: newest run, -1 when empty
  Vec2* points_ = nullptr;
  OccupancyRun* runs_ = nullptr;
  std::size_t used_ = 0, runs_used_ = 0, capacity_ = 0, run_capacity_ = 0;
  std::size_t peak_points_ = 0, peak_runs_ = 0;
  // The newest line: its id, its first slot, and its forward and backward point counts.
  std::int32_t line_ = -1;
  bool has_line_ = false;
  std::size_t line_first_ = 0;
  std::int32_t forward_ = 0, backward_ = 0, peak_line_ = 0;
};

}  // namespace burin::core::engine
