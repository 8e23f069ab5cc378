#include "segment_grid.hpp"

#include <cstdlib>

#include "burin/core/dead_grid.hpp"

namespace burin::core::engine {

namespace {
constexpr int kFar = -4;  // a cell no bin is near (bins start at 0)

// The grid grown by one cell on every side, so that segments running just outside still
// dilate into the border cells.
BBox grown_box(double x0, double y0, double cw, double ch, int cols, int rows) {
  return {x0 - cw, y0 - ch, x0 + cw * (cols + 1), y0 + ch * (rows + 1)};
}
}  // namespace

void SegmentGrid::set_geometry(double x0, double y0, double cw, double ch, int cols, int rows) {
  x0_ = x0;
  y0_ = y0;
  cw_ = cw;
  ch_ = ch;
  cols_ = cols;
  rows_ = rows;
}

std::size_t SegmentGrid::entries_bound(Vec2 a, Vec2 b) const {
  const BBox box = grown_box(x0_, y0_, cw_, ch_, cols_, rows_);
  std::size_t cells = 0;
  dda_cells(a, b, box, cols_ + 2, rows_ + 2, [&](int, int) { ++cells; });
  return cells * 9;
}

void SegmentGrid::carve(Carver& carver, std::size_t entry_capacity, std::size_t segment_capacity) {
  const std::size_t cells = std::size_t(cols_) * std::size_t(rows_);
  constexpr std::size_t kNarrow = 0xffff;  // the largest offset or id 16 bits hold
  narrow_ = entry_capacity <= kNarrow && segment_capacity <= kNarrow + 1;
  start16_ = items16_ = nullptr;
  start32_ = items32_ = nullptr;
  if (narrow_) {
    start16_ = carver.take<std::uint16_t>(cells + 1);
    items16_ = carver.take<std::uint16_t>(entry_capacity);
  } else {
    start32_ = carver.take<std::uint32_t>(cells + 1);
    items32_ = carver.take<std::uint32_t>(entry_capacity);
  }
  entry_capacity_ = entry_capacity;
}

bool SegmentGrid::build(const Segment* segments, std::size_t count) {
  if (narrow_ && count > 0x10000) {  // more segments than were carved for: ids would not fit
    segments_ = segments;
    count_ = entries_ = 0;
    for (std::size_t i = 0; i <= std::size_t(cols_) * std::size_t(rows_); ++i) start16_[i] = 0;
    return false;
  }
  return narrow_ ? fill(start16_, items16_, segments, count)
                 : fill(start32_, items32_, segments, count);
}

template <class Index>
bool SegmentGrid::fill(Index* start_, Index* items_, const Segment* segments, std::size_t count) {
  segments_ = segments;
  count_ = 0;
  entries_ = 0;
  const std::size_t cells = std::size_t(cols_) * std::size_t(rows_);
  for (std::size_t i = 0; i <= cells; ++i) start_[i] = 0;
  if (count == 0) return true;
  const BBox box = grown_box(x0_, y0_, cw_, ch_, cols_, rows_);
  // Visits each bin of the 3x3-dilated raster of segment s once (grown grid: cell c is c - 1).
  // A segment's DDA cells are monotone in both coordinates, so a bin near an earlier cell is
  // also near the cell just before this one: comparing with the previous cell (and the one
  // before it, should rounding step back at the capping sample) finds every repeat without a
  // per-bin scratch array.
  auto each_bin = [&](const Segment& seg, auto&& put) {
    int pc[2] = {kFar, kFar}, pr[2] = {kFar, kFar};  // the last two DDA cells
    dda_cells(seg.a, seg.b, box, cols_ + 2, rows_ + 2, [&](int c1, int r1) {
      const int c = c1 - 1, r = r1 - 1;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int cc = c + dc, rr = r + dr;
          if (cc < 0 || rr < 0 || cc >= cols_ || rr >= rows_) continue;
          bool seen = false;
          for (int k = 0; k < 2; ++k)
            seen = seen || (std::abs(cc - pc[k]) <= 1 && std::abs(rr - pr[k]) <= 1);
          if (!seen) put(std::size_t(rr) * std::size_t(cols_) + std::size_t(cc));
        }
      pc[1] = pc[0];
      pr[1] = pr[0];
      pc[0] = c;
      pr[0] = r;
    });
  };
  // Counting stops at the capacity, so that no count (nor any offset) outgrows Index.
  std::size_t total = 0;
  for (std::uint32_t s = 0; s < count; ++s)
    each_bin(segments[s], [&](std::size_t bin) {
      if (++total <= entry_capacity_) ++start_[bin + 1];
    });
  if (total > entry_capacity_) {
    for (std::size_t i = 0; i <= cells; ++i) start_[i] = 0;
    return false;
  }
  for (std::size_t i = 0; i < cells; ++i) start_[i + 1] = Index(start_[i + 1] + start_[i]);
  count_ = count;
  entries_ = start_[cells];
  // Fill, with start_ shifted by one as cursors.
  for (std::size_t i = cells; i > 0; --i) start_[i] = start_[i - 1];
  start_[0] = 0;
  for (std::uint32_t s = 0; s < count; ++s)
    each_bin(segments[s], [&](std::size_t bin) { items_[start_[bin + 1]++] = Index(s); });
  return true;
}

bool SegmentGrid::blocked(Vec2 p, Vec2 q) const {
  if (count_ == 0) return false;
  return traverse(p, q, [&](int c, int r) {
    return for_bin(c, r, [&](std::uint32_t s) {
      return crossing_param(p, q, segments_[s].a, segments_[s].b, false) >= 0;
    });
  });
}

}  // namespace burin::core::engine
