// Sampling width, spacing and direction at a point (paper 6.3): bilinear between the four
// surrounding cell centres, minus disqualified cells (dead cells, and cells whose centre the
// barriers hide from the point); three valid cells -> distance weighting, two sharing a column
// or row -> linear, two diagonal -> distance weighting, one -> its value, none -> indeterminate.
#pragma once
#include <cstdint>

#include "burin/core/shape_view.hpp"
#include "segment_grid.hpp"

namespace burin::engine {

struct FieldSample {
  double width = 0;        // mm
  double spacing = 0;      // mm
  Vec2 dir;                // unit major eigenvector of the tensor; its sign is arbitrary
  bool valid = false;      // false: indeterminate space (all four cells disqualified)
  bool dir_valid = false;  // false: isotropic tensor, no preferred direction
};

// Unit major eigenvector of [xx xy; xy yy]; false when the tensor is (nearly) isotropic.
bool tensor_direction(double xx, double xy, double yy, Vec2& dir);

class FieldSampler {
 public:
  void init(const ShapeView& shape, const std::uint8_t* dead, const SegmentGrid* barriers);
  FieldSample sample(Vec2 p) const { return blend(p, true, true); }
  // The same without width and spacing (left 0), for midpoints where only the direction counts.
  FieldSample sample_direction(Vec2 p) const { return blend(p, false, true); }
  // The same without the direction (dir_valid false), where only the spacing counts.
  FieldSample sample_scalars(Vec2 p) const { return blend(p, true, false); }
  // Field cell containing p, clamped to the grid.
  int cell_col(double x) const;
  int cell_row(double y) const;
  bool dead_at(Vec2 p) const {
    return dead_ != nullptr &&
           dead_[std::size_t(cell_row(p.y)) * std::size_t(cols_) + std::size_t(cell_col(p.x))] != 0;
  }

 private:
  struct Stencil {  // the cells a sample blends and their weights (zero: not used)
    std::size_t idx[4];
    double w[4];
  };
  bool stencil(Vec2 p, Stencil& st) const;  // false: indeterminate
  FieldSample blend(Vec2 p, bool scalars, bool dir) const;
  bool direction(const Stencil& st, Vec2& dir) const;
  template <class Get>
  bool direction_with(const Stencil& st, Vec2& dir, Get tensor_at) const;  // tensor_at(k): slot k
  GridValues width_, spacing_;
  TensorValues dir_;
  // Plain arrays when the grids are plain doubles (always on the host): read directly, the
  // coded forms' per-value decoding costs a tenth of the engine's time.
  const double* width_f64_ = nullptr;
  const double* spacing_f64_ = nullptr;
  // The three tensor channels interleaved, as a HatchingShape holds them (host).
  const Tensor* tensors_ = nullptr;
  bool uniform_dir_ = false;  // all three tensor channels stored once (a job)
  const std::uint8_t* dead_ = nullptr;
  const SegmentGrid* barriers_ = nullptr;
  double x0_ = 0, y0_ = 0, cw_ = 1, ch_ = 1, inv_cw_ = 1, inv_ch_ = 1;
  // The last uniform tensor and its direction (see direction()); a cache, hence mutable.
  mutable Tensor cached_tensor_;
  mutable Vec2 cached_dir_;
  mutable bool cached_ = false, cached_dir_valid_ = false;
  int cols_ = 0, rows_ = 0;
};

}  // namespace burin::engine
