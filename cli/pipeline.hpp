// Shared glue for every command that turns a scene into pen paths: load -> hatch -> plan.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "burin/core/hatch.hpp"
#include "burin/core/scene.hpp"
#include "burin/core/svg_import.hpp"
#include "burin/gcode/placement.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/machine/profile.hpp"

namespace burin::cli {

// The layout options (docs/layout.md) as typed; layout_of() checks and converts them.
struct LayoutArgs {
  std::string paper, orientation = "auto", rotate, center, offset, margin;
  double scale = 1;
  bool fit = false;
  CLI::Option* center_option = nullptr;  // counts a bare --center
};
// --paper --orientation --rotate --center --fit --scale --offset --margin on `cmd`.
void add_layout_options(CLI::App* cmd, LayoutArgs& args);
// Throws InputError naming the option.
gcode::LayoutOptions layout_of(const LayoutArgs& args);

// How a picture given instead of a scene (photo.png / photo.jpg) becomes hatching
// (docs/tone.md): --tone-drive, --tone-direction, --tone-layers, --tone-cell.
struct PictureArgs {
  std::string drive = "spacing", direction = "keep";
  int layers = 4;
  double cell = 1;
};
void add_picture_options(CLI::App* cmd, PictureArgs& args);
// The scene at `path`; a picture is fitted onto `machine`'s default paper (A4 and a 0.3 mm
// nib without one) and drawn for its first pen's nib.
core::Scene load_scene_or_picture(const std::string& path, const PictureArgs& picture,
                                  const MachineProfile* machine,
                                  const core::SvgImportOptions& svg = {});
// How an SVG is read (docs/any-drawing.md): --auto, --angle.
struct DrawingArgs {
  bool automatic = false;       // --auto: fills and strokes, whatever the labels
  double angle = std::nan("");  // --angle: hatching angle of fills without their own
};
void add_drawing_options(CLI::App* cmd, DrawingArgs& args);
// The reader's options with the machine's pens (colours and nibs) for auto mode.
core::SvgImportOptions svg_options(const DrawingArgs& args, const MachineProfile& machine);
// load_scene_or_picture() with those options; the scene's warnings go to stderr unless quiet.
core::Scene load_drawing(const std::string& path, const DrawingArgs& args,
                         const MachineProfile& machine, bool quiet,
                         const PictureArgs& picture = PictureArgs{});

// hatch_scene() with a progress bar that moves shape by shape; stats into *total if given.
std::vector<core::Mark> hatch_with_progress(const core::Scene& scene,
                                            const core::HatchOptions& hatch, bool quiet,
                                            core::HatchStats* total = nullptr);

// A mark whose pen the machine lacks is drawn with the machine's first pen, by every output
// (G-code, HP-GL, the simulator, watch, hatch --machine): its pen number becomes that one's,
// with "warning: shape "sky" uses pen 7, which hp7475a does not have (pens 1-3): drawn with pen
// 1 (NAME)" on stderr once per shape, even when quiet.
void use_known_pens(std::vector<core::Mark>& marks, const MachineProfile& machine);

// Loads the scene (JSON or SVG), hatches it, places it on the sheet (the one placement every
// output uses) and plans the marks for `machine`. Progress, the placement and a one-line
// summary go to stderr unless quiet. Throws InputError / std::runtime_error.
gcode::Plan plan_scene_file(const std::string& scene_path, const MachineProfile& machine,
                            const gcode::PlanOptions& options, const core::HatchOptions& hatch,
                            const gcode::LayoutOptions& layout, bool quiet,
                            const PictureArgs& picture = PictureArgs{},
                            const DrawingArgs& drawing = {});

// --seeding's value (grid, line, neighbour; CLI11 has already checked it) as the engine's enum.
core::Seeding seeding_of(const std::string& name);

// "auto" -> 0, "1".."999" -> N; anything else throws InputError naming the option.
int parse_passes_option(const std::string& text);

}  // namespace burin::cli
