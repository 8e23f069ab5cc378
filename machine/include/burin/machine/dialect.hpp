// The dialects burin speaks, and the machine layer's part of each (docs/adding-a-dialect.md).
//
// A dialect is one unit made of four parts, one per layer, each an abstract interface the
// dialect implements completely (a missing function is a compile error: the class stays
// abstract):
//   machine::MachineDialect   here: profile keys, scene <-> machine mapping, reach, home
//   gcode::DialectWriter      writer, time estimate, fit check          (gcode/dialect_writer.hpp)
//   plotter::DialectStreamer  streamer, resume preamble (plotter/dialect_streamer.hpp)
//   sim::DialectSim           interpreter, device emulator              (sim/dialect_sim.hpp)
// Each layer picks its part in ONE `switch` over Dialect without `default` (the file
// <layer>/src/dialects.cpp), so adding an enumerator below makes -Wswitch (an error with
// BURIN_WERROR) name every place the new dialect must fill in. Nothing else compares dialects.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"

namespace burin::machine {

enum class Dialect { grbl, hpgl, ebb };

// Every dialect, in the order of the enum (for listings, loops in tests and messages).
inline constexpr Dialect kDialects[] = {Dialect::grbl, Dialect::hpgl, Dialect::ebb};

struct MachineProfile;
struct PaperProfile;
struct LineMeaning;
class ProfileReader;

// What a protocol reader carries from line to line (MachineDialect::read_line).
struct ReadState {
  Vec2 at;                                // machine units, last commanded XY
  bool at_known = false;                  // an XY position has been commanded
  bool rapid = false;                     // G-code: G0 is modal
  bool motion_known = false;              // G-code: a G0 / G1 has been seen
  int pen = 0;                            // pen in the holder, 0 = unknown / none
  bool x_known = false, y_known = false;  // G-code: each axis set absolutely since the start
  bool relative = false;                  // G-code: G91 in force
  double mm_per_unit = 1;                 // G-code: 25.4 under G20
};

// Axis-aligned box in machine units.
struct MachineBox {
  Vec2 lo, hi;
};

class MachineDialect {
 public:
  virtual ~MachineDialect() = default;
  virtual Dialect dialect() const = 0;
  // The profile's `dialect = "..."` value ("grbl").
  virtual const char* key() const = 0;
  // What the writer produces, for messages ("G-code", "HP-GL").
  virtual const char* language() const = 0;
  // The device the simulator emulates ("GRBL 1.1h").
  virtual const char* device_name() const = 0;
  // The `burin` sub-command that writes a job file of this dialect ("gcode").
  virtual const char* write_command() const = 0;
  // The profile `burin gcode|hpgl|preview` uses when none is given.
  virtual const char* default_profile() const = 0;
  // File name endings of job files in this language (".gcode", ...).
  virtual std::vector<std::string> file_suffixes() const = 0;
  // The write command's one-line description and its --help examples.
  virtual const char* write_description() const = 0;
  virtual const char* write_examples() const = 0;
  // How the device words a rejected line, e.g. "error:20", "HP-GL error 1".
  virtual std::string device_error(int code) const = 0;

  // Reads this dialect's keys of the [machine] table into its part of the profile. Every
  // dialect's keys are read from every profile (a profile may carry another's keys).
  virtual void read_keys(ProfileReader& reader, MachineProfile& m) const = 0;
  // The same for each [[paper]] table.
  virtual void read_paper_keys(ProfileReader& reader, PaperProfile& paper) const = 0;
  // Checks for a profile of this dialect once it is read whole; throws InputError naming
  // m.source and the key.
  virtual void check_profile(const MachineProfile& m) const = 0;
  // A sheet the profile does not list: what the dialect needs of it beyond its size.
  virtual void complete_paper(PaperProfile& sheet, const MachineProfile& m) const = 0;

  // Scene mm (origin top-left of the paper, y down) <-> machine units (machine_map.hpp).
  virtual Vec2 to_machine(Vec2 scene_mm, const MachineProfile& m,
                          const PaperProfile& paper) const = 0;
  virtual Vec2 to_scene(Vec2 machine_units, const MachineProfile& m,
                        const PaperProfile& paper) const = 0;
  // Where the pen rests between plots, machine units.
  virtual Vec2 home(const MachineProfile& m, const PaperProfile& paper) const = 0;
  // The part of the machine the pen can reach on this sheet, machine units.
  virtual MachineBox reach(const MachineProfile& m, const PaperProfile& paper) const = 0;
  // Machine units per mm (for messages and device-grid snapping).
  virtual double units_per_mm() const = 0;

  // What a bare line of this language does, read by the protocol's rules (comments as the
  // device treats them). For text that did not come from a writer: a job file, a hand-made
  // line. The one reader of the language's text on the host side.
  virtual LineMeaning read_line(const std::string& text, const MachineProfile& m,
                                ReadState& state) const = 0;
};

// The machine layer's registry: one switch (machine/src/dialects.cpp).
const MachineDialect& machine_dialect(Dialect dialect);
// By the profile key ("grbl"); nullopt if no dialect has it.
std::optional<Dialect> dialect_of_key(const std::string& key);
// "grbl, hpgl" — for messages.
std::string dialect_keys();

}  // namespace burin::machine
