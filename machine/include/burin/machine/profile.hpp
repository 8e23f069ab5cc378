// Machine, pen and paper profiles (configs/machines/*.toml, docs/profiles.md).
// Every field states its unit. Loaded by load_machine_profile(); a bad key throws InputError.
//
// A profile is a common part (work area, motion, pens, papers, serial link) plus one part per
// dialect (grbl_profile.hpp, hpgl_profile.hpp), each read by its dialect (read_keys). The
// parts are base classes, so a field reads `machine.servo_up` whatever part holds it.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "burin/machine/dialect.hpp"
#include "burin/machine/ebb_profile.hpp"
#include "burin/machine/flow.hpp"
#include "burin/machine/grbl_profile.hpp"
#include "burin/machine/hpgl_profile.hpp"

namespace burin::machine {

enum class Origin { top_left, bottom_left, top_right, bottom_right };  // machine origin corner

// A USB serial adapter or board that usually drives this machine (`burin doctor` names the
// profile when one is plugged in).
struct UsbId {
  int vid = 0, pid = 0;  // USB vendor and product id
};

struct PenProfile {
  int number = 1;  // SPn for HPGL, layer number for G-code/SVG
  std::string name = "pen";
  double nib_width = 0.3;          // mm
  std::string colour = "#000000";  // sRGB hex, for previews and SVG
};

// Blank borders of a sheet the layout keeps ink out of (docs/layout.md).
struct Margins {
  double top = 0, right = 0, bottom = 0, left = 0;  // mm
};

struct PaperProfile : HpglPaperPart {
  std::string name = "A4";
  double width = 210, height = 297;  // mm, as placed on the machine (scene x along width)
  Margins margin;                    // mm, default margins of this sheet (--margin overrides)
};

struct MachineProfile : GrblProfilePart, HpglProfilePart, EbbProfilePart {
  std::string name;    // e.g. "generic-grbl-servo"
  std::string source;  // file it was read from
  Dialect dialect = Dialect::grbl;

  // Work area and coordinate mapping (scene mm -> machine units).
  double travel_x = 300, travel_y = 200;  // mm, machine travel limits (GRBL $130/$131)
  Origin origin = Origin::top_left;
  bool flip_x = false, flip_y = false;
  double offset_x = 0, offset_y = 0;  // mm, added after the mapping

  // Motion (used by the time estimate and the simulator's motion model).
  double draw_feed = 3000;           // mm/min, pen-down moves
  double travel_feed = 6000;         // mm/min, pen-up moves
  double acceleration = 500;         // mm/s^2 (GRBL $120)
  double junction_deviation = 0.01;  // mm (GRBL $11)

  // Pen up/down settling.
  double pen_up_delay = 0.15;    // s, dwell after lifting (G4 P)
  double pen_down_delay = 0.15;  // s, dwell after dropping

  // Output formatting.
  int decimals = 3;                  // fixed decimals, trailing zeros dropped
  double simplify_tolerance = 0.02;  // mm, Douglas-Peucker
  double merge_tolerance = 0.05;     // mm, join pen paths whose ends meet

  // Serial link.
  int baud = 115200;
  Flow flow_control = Flow::none;
  int rx_buffer = 128;         // bytes (GRBL) / 1024 (HP 7475A)
  std::vector<UsbId> usb_ids;  // boards that usually drive it, "VVVV:PPPP" hex in the TOML

  std::vector<PenProfile> pens{PenProfile{}};
  std::vector<PaperProfile> papers{PaperProfile{}};
  std::string default_paper = "A4";

  const PenProfile& pen(int number) const;  // falls back to the first pen
  // A [[paper]] entry by name, else a standard sheet (standard_paper(), completed by the
  // dialect: HPGL takes the window of the smallest profile sheet that holds it). Throws
  // InputError if neither.
  PaperProfile paper(const std::string& name) const;
  // The machine layer's part of this profile's dialect.
  const MachineDialect& dialect_part() const { return machine_dialect(dialect); }
};

// ISO A0..A10 and B0..B10, Letter, Legal, Tabloid (Ledger = Tabloid landscape), each as
// NAME (portrait), NAME-portrait or NAME-landscape, case-insensitive; or "WxHmm" such as
// "300x200mm". No device window (HPGL windows come from the profile). nullopt if unknown.
std::optional<PaperProfile> standard_paper(const std::string& name);

// name: a file path, or a bare name looked up as configs/machines/NAME.toml (searched relative
// to the working directory, then to BURIN_CONFIG_DIR, then to the installed data dir).
MachineProfile load_machine_profile(const std::string& name_or_path);
// The candidate files load_machine_profile(NAME) tries, in order (for messages and tests).
std::vector<std::string> machine_profile_search_paths(const std::string& name);
// Parses TOML text; source_name is used in messages.
MachineProfile parse_machine_profile(const std::string& toml_text, const std::string& source_name);

}  // namespace burin::machine

// The profile vocabulary is used by every layer: its names are also burin's.
namespace burin {
using machine::Dialect;
using machine::load_machine_profile;
using machine::machine_profile_search_paths;
using machine::MachineProfile;
using machine::Margins;
using machine::Origin;
using machine::PaperProfile;
using machine::parse_machine_profile;
using machine::PenLift;
using machine::PenProfile;
using machine::standard_paper;
using machine::UsbId;
}  // namespace burin
