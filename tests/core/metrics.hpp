// Quality metrics of hatching (the paper's Section 6; docs/engine.md, "Measured quality"), measured
// on marks independently of the engine's own data structures: spacing ratio, cavities, barrier
// crossings, points outside the mask, tangent agreement with the field.
#pragma once
#include <cstddef>
#include <functional>
#include <vector>

#include "burin/core/mark.hpp"
#include "burin/core/scene.hpp"

namespace burin::test {

struct SpacingStats {
  double mean = 0, cv = 0, p5 = 0, p95 = 0;  // of (distance to nearest other mark) / d_sep
  std::size_t samples = 0;
};

// Plain bilinear field samples (no barrier rules: metrics keep away from barriers).
double field_spacing(const core::HatchingShape& s, Vec2 p);
Vec2 field_direction(const core::HatchingShape& s, Vec2 p);  // unit, sign arbitrary

bool inside_mask(const core::HatchingShape& s, Vec2 p);  // even-odd over all mask curves
double distance_to_mask_edges(const core::HatchingShape& s, Vec2 p);
double distance_to_barriers(const core::HatchingShape& s, Vec2 p);  // 1e300 without barriers

// Spine points farther than d_sep from mask edges and barriers: nearest *other* mark / d_sep.
SpacingStats spacing_ratio(const core::HatchingShape& s, const std::vector<core::Mark>& marks);
// The same over the spine points `keep` accepts too (critical points: outside their discs).
SpacingStats spacing_ratio(const core::HatchingShape& s, const std::vector<core::Mark>& marks,
                           const std::function<bool(Vec2)>& keep);
// The radius of the largest mark-free disc centred within `radius` of `centre` (and inside the
// mask): the largest distance from such a centre, on a grid of d_sep/8, to the nearest mark.
double largest_empty_disc(const core::HatchingShape& s, const std::vector<core::Mark>& marks,
                          Vec2 centre, double radius);
// Marks whose ink overlaps itself: two of its segments more than 2 d_sep apart along the mark
// (around a closed mark, the shorter way) that cross, or have places (8 along each) closer
// than their half widths there add up to. `within_test`: closer than d_sep / 2 instead (the d_test
// that keeps different marks apart).
std::size_t self_overlapping_marks(const core::HatchingShape& s,
                                   const std::vector<core::Mark>& marks, bool within_test = false);
// Fraction of interior sample points (a grid of d_sep/4) farther than 0.75 d_sep from every mark.
double cavity_fraction(const core::HatchingShape& s, const std::vector<core::Mark>& marks);
// Mark segments that cross a barrier segment.
std::size_t barrier_crossings(const core::HatchingShape& s, const std::vector<core::Mark>& marks);
// Mark points outside the mask by more than `tolerance` mm.
std::size_t points_outside_mask(const core::HatchingShape& s, const std::vector<core::Mark>& marks,
                                double tolerance = 0.05);
// Fraction of mark segments farther than `margin` from barriers (and one d_sep from the mask
// edge) whose direction is within `degrees` of the field direction at their midpoint.
double tangent_agreement(const core::HatchingShape& s, const std::vector<core::Mark>& marks,
                         double degrees, double margin);
// Same, against a caller's direction function per point (leak test: one field per side).
template <class Dir, class Keep>
double tangent_agreement_with(const std::vector<core::Mark>& marks, double degrees, Dir dir,
                              Keep keep);

std::size_t total_points(const std::vector<core::Mark>& marks);

}  // namespace burin::test

#include "metrics_inl.hpp"
