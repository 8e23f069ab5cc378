// The coverage model: how much of the paper a hatching of marks w wide at spacing s covers when
// drawn by a real nib in the passes burin plots (pass maths: burin/base/pass_width.hpp), and its
// inverse, target tone -> (spacing, width, layers). The one home of this maths: tone targets
// (ops), SVG fills and the tone tests all go through it. Tone and coverage: 0 = paper white,
// 1 = full ink. Pure functions, no heap, no exceptions.
#pragma once

namespace burin::core::tone {

// The pen as the planner draws with it.
struct Pen {
  double nib = 0.3;  // mm, the profile's nib width
  int passes = 0;    // the planner's passes option: 0 = auto (enough passes to fill the width)
  // The passes follow the local width (as the planner draws tone shapes, docs/planning.md
  // "Passes that follow the width"), not the mark's widest point.
  bool follow_width = false;
};

// Width (mm) of ink across a mark that is w wide at this point and w_max at its widest, drawn
// by the pen's passes: the union of the nib-wide passes drawn there. At least the nib wherever
// w > 0 (the centre pass), 0 where w <= 0, a step function of w when w_max spans several passes
// — unless the passes follow the width: then max(w, nib) with enough passes.
double drawn_width(double w, double w_max, const Pen& pen);

// Measured packing of the engine's marks: one layer of marks at nominal spacing s covers as
// much as parallel lines at s / packing would (d_sep seeding leaves some gaps up to 2 d_sep,
// tips taper). Fitted on the simulator raster: constant patches of 0.08 .. 0.9 plot at 0.996 ..
// 1.002 of their tone with k = 1 (docs/tone.md, "Measurements").
inline constexpr double kPacking = 1.0;

// Coverage of one layer of marks whose drawn width is d at nominal spacing s.
double layer_coverage(double d, double s);
// Coverage of `layers` layers of coverage c each crossing at angles (independent overlap).
double stacked_coverage(double c, int layers);

// What the tone moves (paper 8.1): the width field, the spacing field or both.
enum class Drive { width, spacing, both };

// The inverse's settings. Defaults for a 0.3 mm nib.
struct Settings {
  Pen pen;
  Drive drive = Drive::spacing;
  double width = 0;            // mm, the marks' width for Drive::spacing (0 = the nib)
  double max_width = 0;        // mm, widest mark for width/both drives (0 = 4 nibs)
  double spacing = 0;          // mm, the fixed spacing for Drive::width (0 = 4 nibs)
  double min_spacing = 0;      // mm (0 = the drawn width: lines touching)
  double max_spacing = 0;      // mm, sparsest hatching (0 = 20 nibs); lighter tones taper out
  int max_layers = 4;          // crosshatch layers, >= 1
  double layer_switch = 0.35;  // per-layer coverage above which one more layer is added
  double white = 1.0 / 255;    // tones at or below this draw nothing
};

// One cell's hatching: every one of `layers` layers has this spacing and width.
struct Hatch {
  double spacing = 0;  // mm
  double width = 0;    // mm; 0 = nothing drawn
  int layers = 0;      // 0 where the tone is white
};

// The hatching whose coverage is `tone` (clamped to [0, 1]); the lightest reachable tone
// (max spacing) is drawn as marks whose width tapers to 0 at white. Layers are added where one
// more keeps each layer's coverage at or below layer_switch; all layers share the tone equally,
// so the total coverage is continuous where a layer appears.
Hatch hatch_for(double tone, const Settings& settings);
// The coverage the model predicts for h (the forward model; hatch_for's inverse).
double coverage_of(const Hatch& h, const Settings& settings);
// Layers that `tone` needs (0 at white).
int layers_for(double tone, const Settings& settings);

// The settings' defaults filled in (width, max_width, spacing, min/max spacing from the nib).
Settings resolved(const Settings& settings);

}  // namespace burin::core::tone
