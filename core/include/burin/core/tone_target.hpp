// A tone target on a hatching shape (docs/tone.md): a greyscale image, a grid of tones or a
// constant, placed on a rectangle of the page, sampled once into the shape's field grid and
// turned into width and spacing fields (and crosshatch layers for dark tones) by the coverage
// model of burin/core/tone.hpp. Host side: the engine only ever sees the resulting fields.
#pragma once
#include <string>
#include <vector>

#include "burin/core/fields.hpp"
#include "burin/core/scene.hpp"
#include "burin/core/tone.hpp"

namespace burin::core {

// Reads a PNG (Cairo) or JPEG (libjpeg-turbo) by its first bytes; darkness 0 white .. 1 black.
// Throws std::runtime_error naming the file and what was wrong.
GreyImage load_grey_image(const std::string& path);
// The same from the file's bytes (an SVG's embedded data: URI); `name` for messages.
GreyImage decode_grey_image(const std::string& bytes, const std::string& name);
GreyImage decode_grey_png(const std::string& bytes, const std::string& name);  // Cairo
// A data: URI's payload (base64 or percent-free plain), "" when `uri` is no data: URI.
std::string data_uri_bytes(const std::string& uri);

struct ToneTarget {
  GreyImage tone;  // 0 white .. 1 black, row-major from the top (a constant: 1 x 1)
  BBox place;      // mm, the rectangle the tone is stretched over
};

struct ToneOptions {
  tone::Settings settings;
  double cell = 0;               // mm, field cell size; 0 = keep the shape's grid
  bool image_direction = false;  // direction from the target's structure tensor
  double direction_sigma = 2;    // mm, smoothing of that tensor
  std::vector<double> angles;    // degrees per layer; empty = 0, 90, 45, 135, 22.5, ...
  int refine = 2;                // rounds of spacing refinement against the engine (tone_refine)
  double canvas_width = 210, canvas_height = 297;  // mm, for the refinement's engine runs
};

// Mean tone over each cell of the shape's grid (pixels whose centres fall in the cell; the
// nearest pixel for cells smaller than one), 0 where the cell lies off the placed target.
std::vector<double> tone_on_grid(const HatchingShape& shape, const ToneTarget& target);

// Rotation (degrees, clockwise on the page) of layer k (0 = the shape itself).
double tone_layer_angle(int k, const std::vector<double>& angles);

// The shape's width and spacing from the target; returns the shape followed by its extra
// layers "<name>#k" (k = 1 .. max_layers - 1, each with its own fields, width 0 wherever the
// tone needs fewer layers) when any cell needs them.
std::vector<HatchingShape> apply_tone(const HatchingShape& shape, const ToneTarget& target,
                                      const ToneOptions& options);

// Edge-tangent flow: the structure tensor of the target (gradients smoothed over sigma mm),
// turned 90 degrees, mixed into each cell's direction by its coherence.
void direction_from_tone(HatchingShape& shape, const ToneTarget& target, double sigma_mm);

}  // namespace burin::core

namespace burin::core {

// `burin hatch photo.png`: the picture as a scene of its own, one shape whose mask is the
// picture's rectangle fitted (aspect kept, centred) into the canvas inside the margin, with a
// tone op of the picture on it.
struct PictureOptions {
  double canvas_width = 210, canvas_height = 297;  // mm
  double margin = 10;                              // mm
  tone::Settings settings;                         // nib, drive, layers
  double cell = 1;                                 // mm, field cell
  bool image_direction = false;
  double direction_degrees = 45;  // the first layer's direction when not from the image
};
bool is_picture_path(const std::string& path);  // .png, .jpg, .jpeg (any case)
// Throws InputError naming the file when it cannot be read as a picture.
Scene picture_scene(const std::string& path, const PictureOptions& options);

}  // namespace burin::core
