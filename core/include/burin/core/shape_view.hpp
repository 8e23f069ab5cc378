// A hatching shape as the engine reads it: plain pointers and counts, no owning containers, so
// the same engine sources run on the host (over a HatchingShape) and on a microcontroller (over
// a job buffer received on the UART, burin/core/job.hpp) without a heap.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

#include "burin/base/vec2.hpp"
#include "burin/core/barrier_role.hpp"
#include "burin/core/tensor.hpp"

namespace burin::core {

// Choppiness above this would ask for marks a tenth of their continuous length and shorter.
constexpr double kMaxChoppiness = 0.9;

// Curves stored back to back: curve i is points[ends[i-1] .. ends[i]) (ends[-1] = 0).
struct PolylineList {
  const Vec2* points = nullptr;
  const std::uint32_t* ends = nullptr;  // count entries, non-decreasing
  std::size_t count = 0;

  std::size_t size() const { return count; }
  std::span<const Vec2> operator[](std::size_t i) const {
    const std::uint32_t lo = i == 0 ? 0 : ends[i - 1];
    return {points + lo, ends[i] - lo};
  }
  struct iterator {
    const PolylineList* list;
    std::size_t i;
    std::span<const Vec2> operator*() const { return (*list)[i]; }
    iterator& operator++() {
      ++i;
      return *this;
    }
    bool operator!=(const iterator& o) const { return i != o.i; }
  };
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, count}; }
};

// One grid's values (cols * rows, row-major from the top row) in the form they are stored, each
// exact: doubles (a stride of 3 views one channel of interleaved tensors, a stride of 0 is a
// uniform grid stored once), decimal integers m / 10^k, the quotient correctly rounded as a
// parser rounds "m e-k", or indices into a palette of the grid's distinct doubles — the job
// format's compact codings (burin/core/job.hpp).
struct GridValues {
  const double* f64 = nullptr;  // value i is f64[i * stride] ...
  std::size_t stride = 1;
  const std::int32_t* dec = nullptr;  // ... or, when set, dec[i] / divisor
  double divisor = 1;                 // 10^k, k in 0 .. 9
  const double* palette = nullptr;    // ... or, when set, palette[index8 or index16[i]]
  const std::uint8_t* index8 = nullptr;
  const std::uint16_t* index16 = nullptr;
  std::size_t count = 0;

  std::size_t size() const { return count; }
  // Plain doubles, read by pointer (f64 and uniform codings).
  bool doubles() const { return dec == nullptr && palette == nullptr; }
  double operator[](std::size_t i) const {
    if (dec != nullptr) return static_cast<double>(dec[i]) / divisor;
    if (palette != nullptr) return palette[index8 != nullptr ? index8[i] : index16[i]];
    return f64[i * stride];
  }
};

struct TensorValues {
  GridValues xx, xy, yy;
  std::size_t size() const { return xx.size(); }
  Tensor operator[](std::size_t i) const { return {xx[i], xy[i], yy[i]}; }
};

struct ShapeView {
  const char* name = "";  // NUL-terminated; copied into every MarkView
  int pen = 1;
  BBox bbox;               // mm
  int cols = 0, rows = 0;  // field resolution
  GridValues width;        // mm
  GridValues spacing;      // mm
  TensorValues direction;
  // Choppiness c in [0, kMaxChoppiness] per cell (docs/engine.md, "Choppiness"); count 0: none,
  // every mark continuous (the paper's).
  GridValues choppiness;
  // Opacity in [0, 1] per cell (a soft mask's fade: ink per unit length of mark); count 0: none.
  GridValues opacity;
  PolylineList mask;                           // closed curves, even-odd
  PolylineList barriers;                       // open polylines
  const BarrierRole* barrier_roles = nullptr;  // null: all ordinary; else barriers.count roles
  double step = 0;                             // mm; 0 = smallest spacing
  // The planner's passes follow the local width (HatchingShape::passes_follow_width): the
  // engine ignores it; the firmware's G-code co-processor plans with it.
  bool passes_follow_width = false;
  double cell_w() const { return bbox.width() / cols; }
  double cell_h() const { return bbox.height() / rows; }
  BarrierRole barrier_role(std::size_t i) const {
    return barrier_roles != nullptr ? barrier_roles[i] : BarrierRole{};
  }
};

}  // namespace burin::core
