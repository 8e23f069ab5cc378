// The occupancy grid (paper 6.2): points of finished streamlines binned in square cells,
// each cell a singly linked list threaded through one fixed pool. The streamline in progress
// is inserted as it grows (so it can avoid itself when it loops); a rejected streamline is
// rolled back, which is cheap because its points are the newest in the pool and at the head
// of every list they joined.
#pragma once
#include <cstddef>
#include <cstdint>

#include "arena.hpp"
#include "burin/core/geometry.hpp"
#include "segment_grid.hpp"

namespace burin::engine {

struct OccupancyPoint {
  double x, y;         // mm
  std::int32_t next;   // next point in the same cell, -1 ends the list
  std::int32_t line;   // streamline id
  std::int32_t index;  // position along its streamline (seed 0, forward +, backward -)
  std::int32_t pad;
};

class Occupancy {
 public:
  // Paper 6.2 cell size: the smallest spacing, clamped so that the grid's smaller dimension
  // is >= 15 cells and its larger one <= 500 cells.
  static double cell_size(double width, double height, double min_spacing);
  void set_geometry(double x0, double y0, double width, double height, double min_spacing);
  void carve(Carver& carver, std::size_t point_capacity);
  void clear();

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double cell() const { return w_; }
  std::size_t size() const { return used_; }
  std::size_t capacity() const { return capacity_; }

  bool insert(Vec2 p, std::int32_t line, std::int32_t index);  // false: pool full
  void roll_back_to(std::size_t size);  // removes the newest points down to `size`

  // DISTTONEARESTSTREAMLINE: the distance from p to the nearest stored point, clamped to
  // [dmin, dmax]; points of `self_line` closer than `self_gap` positions to `self_index` and
  // points hidden behind a barrier are ignored.
  double distance(Vec2 p, double dmin, double dmax, std::int32_t self_line, std::int32_t self_index,
                  std::int32_t self_gap, const SegmentGrid* barriers) const;
  // ATLEASTTHISFARAWAY (6.2.2).
  bool at_least(Vec2 p, double dmin, const SegmentGrid* barriers) const;

 private:
  std::size_t cell_of(double x, double y) const;
  double x0_ = 0, y0_ = 0, w_ = 1;
  int cols_ = 0, rows_ = 0, max_ring_ = 0;
  std::int32_t* head_ = nullptr;
  OccupancyPoint* pool_ = nullptr;
  std::size_t used_ = 0, capacity_ = 0;
};

constexpr double kEpsilon = 0.001;  // paper 6.2.2

}  // namespace burin::engine
