// Field operations on hatching shapes (paper Sections 4-5). Pure functions on validated input;
// the JSON recipe layer (ops_replay.cpp) validates and reports errors, these never throw for
// valid arguments. Angles: radians, positive = clockwise as seen on the page (y is down).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "burin/base/grey_image.hpp"
#include "burin/core/laplacian.hpp"
#include "burin/core/scene.hpp"

namespace burin::core {

// ---- tensors (Eq. 1) ----
Tensor tensor_of(Vec2 direction);      // unit structure tensor; (0,0) gives the default
double tensor_angle(const Tensor& t);  // principal direction angle in (-pi/2, pi/2]
Tensor rotate_tensor(const Tensor& t, double radians);       // R t R^T, clockwise on the page
Tensor mix(const Tensor& a, const Tensor& b, double alpha);  // (1-alpha) a + alpha b

// The three tensor components as separate scalar fields (the Laplacian solves each).
struct TensorChannels {
  std::vector<double> xx, xy, yy;
};
TensorChannels split_channels(const TensorGrid& g);
void join_channels(const TensorChannels& ch, TensorGrid& g);

// ---- grid helpers ----
// Paper Section 3: a shape filling a square canvas gets 50 x 50 cells; without a cell size a new
// shape's cells are the canvas's longer side over this.
inline constexpr int kDefaultCellsAcrossCanvas = 50;
inline double default_cell_mm(double canvas_w, double canvas_h) {
  return (canvas_w > canvas_h ? canvas_w : canvas_h) / kDefaultCellsAcrossCanvas;
}
// The most cells a field grid made by set_resolution_by_cell has along one side.
inline constexpr int kMaxFieldCellsPerSide = 1024;
// Grid of a given cell size over `bbox` (at least 1 x 1, at most kMaxFieldCellsPerSide a side).
void set_resolution_by_cell(HatchingShape& shape, double cell_mm);
// Resamples all three fields to cols x rows over the same bbox (bilinear, clamped at the edges).
void resample_fields(HatchingShape& shape, int cols, int rows);
// Bilinear sample at p (clamped to the outer cell centres).
double sample_bilinear(const ScalarGrid& g, const BBox& box, Vec2 p);
Tensor sample_bilinear(const TensorGrid& g, const BBox& box, Vec2 p);
std::size_t cell_index(const HatchingShape& shape, Vec2 p);  // clamped into the grid
BBox bbox_of(const Polyline& points);                        // of all points (x0 <= x1, y0 <= y1)
// Of every point of every curve; an inverted box ({1e300, 1e300, -1e300, -1e300}) when empty.
BBox bbox_of(const std::vector<Polyline>& curves);

// Dirichlet data from strokes, densely sampled (every quarter cell): each cell a stroke passes
// through gets the mean tangent tensor and the mean of a scalar interpolated linearly in arc
// length from s0 (stroke start) to s1 (stroke end).
struct StrokeConstraints {
  std::vector<LaplaceRole> roles;  // known where a stroke passes, else unknown
  std::vector<double> xx, xy, yy, scalar;
  std::vector<double> count;
  explicit StrokeConstraints(const HatchingShape& shape);
  void add(const HatchingShape& shape, const Polyline& stroke, double s0, double s1);
  void finish();  // turns sums into means
};

// ---- 4.1 creation ----
struct GridChoice {
  double cell_mm = 0;  // > 0: cell size; else cols x rows if given; else canvas/50
  int cols = 0, rows = 0;
};
void create_from_strokes(HatchingShape& shape, const Polyline& s0, const Polyline& s1,
                         double spacing, double w0, double w1, const GridChoice& grid,
                         double canvas_w, double canvas_h);
void create_from_curve(HatchingShape& shape, const Polyline& curve, double spacing, double width,
                       const GridChoice& grid, double canvas_w, double canvas_h);

// ---- 4.2 mask editing (Booleans in mask_boolean.cpp) ----
// Grows bbox by whole cells until it covers `box`, keeping the old cells where they were;
// the new cells get Laplacian values with the old box as Dirichlet constraints. Returns false
// when no growth was needed.
bool expand_to_cover(HatchingShape& shape, const BBox& box);

// ---- 4.3 fills ----
enum class FillField { width, spacing, direction, choppiness, opacity };
// ---- soft masks (paper 8.3) ----
// Multiplies the opacity (1 where there is none yet) at each cell centre by its depth inside
// the mask over `width` mm, clamped to [0, 1]: the tone fades from the mask's edge inwards.
void apply_feather(HatchingShape& shape, double width);
// The grid a scalar fill writes: width, spacing, or choppiness / opacity made at their
// neutral value (0 / 1) when the shape has none yet.
ScalarGrid& scalar_target(HatchingShape& shape, FillField field);

enum class FillKind { simple, linear, radial };
enum class RadialMode { source, vortex };
struct Fill {
  FillField field = FillField::width;
  FillKind kind = FillKind::simple;
  double value0 = 0, value1 = 0;  // scalar fields
  double alpha0 = 1, alpha1 = 1;
  Vec2 start, end;  // gradient positions (direction: default the stroke's ends)
  Polyline stroke;  // direction fills
  RadialMode mode = RadialMode::source;
};
void apply_fill(HatchingShape& shape, const Fill& fill);

// ---- 4.4 width from image ----
// Reads a PNG with Cairo; darkness = 1 - luminance (Rec. 709) after compositing over white.
// Throws std::runtime_error naming the file when Cairo cannot read it.
GreyImage load_grey_png(const std::string& path);
// Writes darkness as an 8-bit grey PNG (for tests and field pictures); throws on failure.
void save_grey_png(const std::string& path, const GreyImage& image);
// Mean darkness of the pixels whose centres fall in `cell` (the nearest pixel when none does),
// the image stretched over `place` (mm); pixels clamped onto the image.
double image_mean(const GreyImage& image, const BBox& place, const BBox& cell);
void width_from_image(HatchingShape& shape, const GreyImage& image, double max_width,
                      double canvas_w, double canvas_h);

// ---- 4.5 multiplication ----
void multiply_field(ScalarGrid& field, double factor);

// ---- 4.6 crosshatching: copies 1..n, named "<name>#i", rotated by i*alpha/n ----
std::vector<HatchingShape> crosshatch_copies(const HatchingShape& shape, double alpha_radians,
                                             int layers);

// ---- 5 distance transforms (mm, cell centre to nearest seed cell centre) ----
// Toivanen-style two-pass chamfer transform (3x3 mask with exact axis/diagonal cell steps).
std::vector<double> distance_two_pass(int cols, int rows, double cell_w, double cell_h,
                                      const std::vector<std::uint8_t>& seeds);
// Dead cells (paper 5, Fig. 16): 1 where a segment of a barrier that splits any of the fields
// `splits` (BarrierFlag bits) rasterizes, else 0; row-major.
std::vector<std::uint8_t> compute_dead_cells(const HatchingShape& shape,
                                             std::uint8_t splits = kSplitsAll);
// Dijkstra over 4-neighbour steps that never enter dead cells; unreachable cells: +infinity.
std::vector<double> distance_dijkstra(int cols, int rows, double cell_w, double cell_h,
                                      const std::vector<std::uint8_t>& seeds,
                                      const std::vector<std::uint8_t>& dead);

// ---- 5.1 blend stroke ----
struct Blend {
  FillField field = FillField::width;
  Polyline stroke;
  double radius = 5;              // mm, effect radius
  double alpha = 1;               // overall alpha
  double value0 = 0, value1 = 0;  // width/spacing at the stroke's start and end
};
void apply_blend(HatchingShape& shape, const Blend& blend);
// Weight of a cell at distance d (mm) from the stroke: 1 at the stroke, smoothly 0 at radius.
double blend_falloff(double d, double radius);

// ---- 5.2 multi-dir ----
LaplaceResult apply_multi_dir(HatchingShape& shape, const std::vector<Polyline>& guides);

}  // namespace burin::core
