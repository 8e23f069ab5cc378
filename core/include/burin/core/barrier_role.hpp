// What one barrier curve does (paper Section 8: "better for a barrier to apply only to one or
// two of the fields ... so that streamlines did not terminate at them but abruptly changed
// their widths instead", and 7.1's tapered ends). The paper's barrier stops streamlines and
// splits all three fields; a barrier that does not stop them splits only the fields named.
// 16 bytes, the very layout the job format stores (burin/core/job.hpp), so a job's roles are
// read in place.
#pragma once
#include <cstdint>

namespace burin::core {

enum BarrierFlag : std::uint8_t {
  kSplitsWidth = 1,      // the width field is sampled from the point's own side only
  kSplitsSpacing = 2,    // ... the spacing field
  kSplitsDirection = 4,  // ... the direction field
  kStops = 8,            // streamlines end at it (and it hides marks from each other)
};
constexpr std::uint8_t kSplitsAll = kSplitsWidth | kSplitsSpacing | kSplitsDirection;
constexpr std::uint8_t kOrdinaryBarrier = kSplitsAll | kStops;

struct BarrierRole {
  std::uint8_t flags = kOrdinaryBarrier;
  std::uint8_t zero[7] = {};
  double taper = 0;  // mm: marks that end on this (stopping) barrier taper to 0 over this length
  bool ordinary() const { return flags == kOrdinaryBarrier && taper == 0; }
  bool stops() const { return (flags & kStops) != 0; }
};
static_assert(sizeof(BarrierRole) == 16);

}  // namespace burin::core
