#include "field_sampler.hpp"
#include "floor_int.hpp"

#include <algorithm>
#include <cmath>

namespace burin::core::engine {

bool tensor_direction(double xx, double xy, double yy, Vec2& dir) {
  const double half_diff = 0.5 * (xx - yy);
  const double root = std::sqrt(half_diff * half_diff + xy * xy);
  const double scale = std::fabs(xx) + std::fabs(yy) + std::fabs(xy);
  if (!(root > 1e-9 * scale) || !(scale > 0)) return false;
  const double major = 0.5 * (xx + yy) + root;
  // Of the two algebraically equal eigenvector forms, take the better conditioned one.
  Vec2 v = xx >= yy ? Vec2{major - yy, xy} : Vec2{xy, major - xx};
  const double len = std::sqrt(v.x * v.x + v.y * v.y);
  if (!(len > 0)) return false;
  dir = v * (1.0 / len);
  return true;
}

void FieldSampler::init(const ShapeView& shape, const std::uint8_t* dead,
                        const SegmentGrid* barriers, const SegmentGrid* fields,
                        const std::uint8_t* field_bits) {
  width_ = shape.width;
  spacing_ = shape.spacing;
  dir_ = shape.direction;
  auto plain = [](const GridValues& g) { return g.doubles() && g.stride == 1; };
  width_f64_ = plain(width_) ? width_.f64 : nullptr;
  spacing_f64_ = plain(spacing_) ? spacing_.f64 : nullptr;
  const TensorValues& t = dir_;
  const bool interleaved = t.xx.doubles() && t.xy.doubles() && t.yy.doubles() && t.xx.stride == 3 &&
                           t.xy.stride == 3 && t.yy.stride == 3 && t.xy.f64 == t.xx.f64 + 1 &&
                           t.yy.f64 == t.xx.f64 + 2;
  tensors_ = interleaved ? reinterpret_cast<const Tensor*>(t.xx.f64) : nullptr;
  auto once = [](const GridValues& g) { return g.doubles() && g.stride == 0; };
  uniform_dir_ = once(t.xx) && once(t.xy) && once(t.yy);
  dead_ = dead;
  barriers_ = barriers != nullptr && !barriers->empty() ? barriers : nullptr;
  fields_ = fields != nullptr && !fields->empty() ? fields : nullptr;
  field_bits_ = field_bits;
  x0_ = shape.bbox.x0;
  y0_ = shape.bbox.y0;
  cw_ = shape.cell_w();
  ch_ = shape.cell_h();
  inv_cw_ = 1 / cw_;
  inv_ch_ = 1 / ch_;
  cached_ = false;
  cols_ = shape.cols;
  rows_ = shape.rows;
}

int FieldSampler::cell_col(double x) const {
  return cell_index((x - x0_) / cw_, cols_);
}
int FieldSampler::cell_row(double y) const {
  return cell_index((y - y0_) / ch_, rows_);
}

bool FieldSampler::stencil(Vec2 p, Stencil& st) const {
  const double u = (p.x - x0_) * inv_cw_ - 0.5, v = (p.y - y0_) * inv_ch_ - 0.5;
  const int i0 = floor_int(u), j0 = floor_int(v);
  const double fx = u - i0, fy = v - j0;
  st.fx = fx;
  st.fy = fy;
  int* col = st.col;
  int* row = st.row;
  for (int k = 0; k < 4; ++k) {
    col[k] = std::clamp(i0 + (k & 1), 0, cols_ - 1);
    row[k] = std::clamp(j0 + (k >> 1), 0, rows_ - 1);
  }
  std::size_t* idx = st.idx;
  for (int k = 0; k < 4; ++k)
    idx[k] = std::size_t(row[k]) * std::size_t(cols_) + std::size_t(col[k]);
  bool* ok = st.ok;
  for (int k = 0; k < 4; ++k) ok[k] = true;
  int valid = 4;
  if (dead_ != nullptr) {
    // A barrier can hide a centre only if it is stored in one of the four bins (3x3 dilation).
    bool near_barrier = false;
    if (barriers_ != nullptr)
      for (int k = 0; k < 4; ++k)
        near_barrier = near_barrier || !barriers_->bin_empty(col[k], row[k]);
    valid = 0;
    for (int k = 0; k < 4; ++k) {
      ok[k] = dead_[idx[k]] == 0;
      if (ok[k] && near_barrier) {
        const Vec2 c{x0_ + (col[k] + 0.5) * cw_, y0_ + (row[k] + 0.5) * ch_};
        const Vec2 d = c - p;  // extended by 1.001 both ways, erring on the blocked side
        ok[k] = !barriers_->blocked(p - d * 0.001, c + d * 0.001);
      }
      valid += ok[k] ? 1 : 0;
    }
  }

  if (valid == 0) return false;
  weigh(ok, valid, fx, fy, st.w);
  return true;
}

void FieldSampler::weigh(const bool ok[4], int valid, double fx, double fy, double w[4]) const {
  w[0] = (1 - fx) * (1 - fy);
  w[1] = fx * (1 - fy);
  w[2] = (1 - fx) * fy;
  w[3] = fx * fy;
  if (valid < 4) {
    int a = -1, b = -1;
    for (int k = 0; k < 4; ++k)
      if (ok[k]) (a < 0 ? a : b) = k;
    const bool same_col = valid == 2 && (a & 1) == (b & 1);
    const bool same_row = valid == 2 && (a >> 1) == (b >> 1);
    for (int k = 0; k < 4; ++k) w[k] = 0;
    if (valid == 1) {
      w[a] = 1;
    } else if (same_col) {  // vertical neighbours: linear in y
      w[a] = 1 - fy;
      w[b] = fy;
    } else if (same_row) {  // horizontal neighbours: linear in x
      w[a] = 1 - fx;
      w[b] = fx;
    } else {  // three cells, or two diagonal ones: inverse-distance weighting
      double sum = 0;
      for (int k = 0; k < 4; ++k) {
        if (!ok[k]) continue;
        const double dx = (k & 1) - fx, dy = (k >> 1) - fy;
        const double dist = std::sqrt(dx * cw_ * dx * cw_ + dy * ch_ * dy * ch_);
        if (dist < 1e-12) {
          for (int m = 0; m < 4; ++m) w[m] = 0;
          w[k] = 1;
          sum = 1;
          break;
        }
        w[k] = 1 / dist;
        sum += w[k];
      }
      for (int k = 0; k < 4; ++k) w[k] /= sum;
    }
  }
}

bool FieldSampler::field_hidden(Vec2 p, const Stencil& st, std::uint8_t hidden[4]) const {
  // As for stopping barriers: only a segment stored in one of the four bins can hide a centre.
  bool near = false;
  for (int k = 0; k < 4; ++k) near = near || !fields_->bin_empty(st.col[k], st.row[k]);
  bool any = false;
  for (int k = 0; k < 4; ++k) {
    hidden[k] = 0;
    if (!near || !st.ok[k]) continue;
    const Vec2 c{x0_ + (st.col[k] + 0.5) * cw_, y0_ + (st.row[k] + 0.5) * ch_};
    const Vec2 d = c - p, a = p - d * 0.001, b = c + d * 0.001;  // as in stencil()
    std::uint8_t bits = 0;
    fields_->traverse(a, b, [&](int col, int row) {
      fields_->for_bin(col, row, [&](std::uint32_t i) {
        const Segment& g = fields_->segment(i);
        if (crossing_param(a, b, g.a, g.b, false) >= 0) bits |= field_bits_[i];
        return false;
      });
      return false;
    });
    hidden[k] = bits;
    any = any || bits != 0;
  }
  return any;
}

void FieldSampler::field_weights(const Stencil& st, const std::uint8_t hidden[4], std::uint8_t bit,
                                 double w[4]) const {
  bool ok[4];
  int valid = 0;
  for (int k = 0; k < 4; ++k) {
    ok[k] = st.ok[k] && (hidden[k] & bit) == 0;
    valid += ok[k] ? 1 : 0;
  }
  // Every centre behind the barrier (a cell thinner than the point's distance to it): the
  // barrier cannot choose a side here, so the sample ignores it.
  if (valid == 0) {
    for (int k = 0; k < 4; ++k) w[k] = st.w[k];
    return;
  }
  weigh(ok, valid, st.fx, st.fy, w);
}

double FieldSampler::scalar(const GridValues& g, const double* plain, const Stencil& st,
                            const double* w) const {
  double sum = 0;
  for (int k = 0; k < 4; ++k) {
    if (w[k] == 0) continue;
    sum += w[k] * (plain != nullptr ? plain[st.idx[k]] : g[st.idx[k]]);
  }
  return sum;
}

bool FieldSampler::direction(const Stencil& st, Vec2& dir) const {
  if (uniform_dir_) {  // one tensor for the whole grid (a job): what the uniform case gives
    if (!cached_) {
      cached_tensor_ = dir_[0];
      cached_dir_valid_ =
          tensor_direction(cached_tensor_.xx, cached_tensor_.xy, cached_tensor_.yy, cached_dir_);
      cached_ = true;
    }
    dir = cached_dir_;
    return cached_dir_valid_;
  }
  if (tensors_ != nullptr)
    return direction_with(st, dir, [&](int k) -> const Tensor& { return tensors_[st.idx[k]]; });
  // Coded grids (a job): each cell's tensor decoded once (a division per value for decimals).
  Tensor t[4];
  for (int k = 0; k < 4; ++k)
    if (st.w[k] != 0) t[k] = dir_[st.idx[k]];
  return direction_with(st, dir, [&](int k) -> const Tensor& { return t[k]; });
}

template <class Get>
bool FieldSampler::direction_with(const Stencil& st, Vec2& dir, Get tensor_at) const {
  // Where every blended cell holds the same tensor (a constant region) the blend is that
  // tensor up to rounding, so its eigenvector is computed once and reused.
  int first = -1;
  bool uniform = true;
  for (int k = 0; k < 4; ++k) {
    if (st.w[k] == 0) continue;
    if (first < 0)
      first = k;
    else
      uniform = uniform && tensor_at(k) == tensor_at(first);
  }
  if (uniform && first >= 0) {
    const Tensor t = tensor_at(first);
    if (!(cached_ && t == cached_tensor_)) {
      cached_tensor_ = t;
      cached_dir_valid_ = tensor_direction(t.xx, t.xy, t.yy, cached_dir_);
      cached_ = true;
    }
    dir = cached_dir_;
    return cached_dir_valid_;
  }
  double xx = 0, xy = 0, yy = 0;
  for (int k = 0; k < 4; ++k) {
    if (st.w[k] == 0) continue;
    const Tensor& t = tensor_at(k);
    xx += st.w[k] * t.xx;
    xy += st.w[k] * t.xy;
    yy += st.w[k] * t.yy;
  }
  return tensor_direction(xx, xy, yy, dir);
}

FieldSample FieldSampler::blend(Vec2 p, bool scalars, bool dir) const {
  FieldSample s;
  Stencil st;
  if (!stencil(p, st)) return s;
  std::uint8_t hidden[4];
  if (fields_ != nullptr && field_hidden(p, st, hidden)) {
    // Non-stopping barriers: each field blends only the cells on p's side of the barriers
    // that split it.
    double w[4];
    if (scalars) {
      field_weights(st, hidden, kSplitsWidth, w);
      s.width = scalar(width_, width_f64_, st, w);
      field_weights(st, hidden, kSplitsSpacing, w);
      s.spacing = scalar(spacing_, spacing_f64_, st, w);
    }
    s.valid = true;
    if (dir) {
      Stencil sd = st;
      field_weights(st, hidden, kSplitsDirection, sd.w);
      s.dir_valid = direction(sd, s.dir);
    }
    return s;
  }
  if (scalars) {
    s.width = scalar(width_, width_f64_, st, st.w);
    s.spacing = scalar(spacing_, spacing_f64_, st, st.w);
  }
  s.valid = true;
  if (dir) s.dir_valid = direction(st, s.dir);
  return s;
}

}  // namespace burin::core::engine
