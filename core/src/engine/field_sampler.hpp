// Sampling width, spacing and direction at a point (paper 6.3): bilinear between the four
// surrounding cell centres, minus disqualified cells (dead cells, and cells whose centre the
// barriers hide from the point); three valid cells -> distance weighting, two sharing a column
// or row -> linear, two diagonal -> distance weighting, one -> its value, none -> indeterminate.
#pragma once
#include <cstdint>

#include "burin/core/shape_view.hpp"
#include "segment_grid.hpp"

namespace burin::core::engine {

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
  // `fields`: barriers that do not stop streamlines, each segment splitting the fields of its
  // bits (BarrierFlag) in `field_bits`; null when there are none.
  void init(const ShapeView& shape, const std::uint8_t* dead, const SegmentGrid* barriers,
            const SegmentGrid* fields = nullptr, const std::uint8_t* field_bits = nullptr);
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
    bool ok[4];  // not disqualified (dead, or hidden by a stopping barrier)
    int col[4], row[4];
    double fx, fy;  // p's bilinear position between the centres
  };
  bool stencil(Vec2 p, Stencil& st) const;  // false: indeterminate
  // Weights for the cells `ok` (the paper's rules by how many are valid); valid > 0.
  void weigh(const bool ok[4], int valid, double fx, double fy, double w[4]) const;
  // The fields' bits of the non-stopping barriers between p and each centre of st.
  bool field_hidden(Vec2 p, const Stencil& st, std::uint8_t hidden[4]) const;
  // st's weights for one field: without the cells a field barrier of `bit` hides.
  void field_weights(const Stencil& st, const std::uint8_t hidden[4], std::uint8_t bit,
                     double w[4]) const;
  double scalar(const GridValues& g, const double* plain, const Stencil& st, const double* w) const;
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
  const SegmentGrid* fields_ = nullptr;
  const std::uint8_t* field_bits_ = nullptr;
  double x0_ = 0, y0_ = 0, cw_ = 1, ch_ = 1, inv_cw_ = 1, inv_ch_ = 1;
  // The last uniform tensor and its direction (see direction()); a cache, hence mutable.
  mutable Tensor cached_tensor_;
  mutable Vec2 cached_dir_;
  mutable bool cached_ = false, cached_dir_valid_ = false;
  int cols_ = 0, rows_ = 0;
};

}  // namespace burin::core::engine
