// G-code as GRBL 1.1 understands it for plotting: G0 G1 G2 G3 G4 G17 G20 G21 G28 G90 G91 G92,
// M0 M3 M5, words F I J K N P R S X Y Z, comments, modal state. The pen number for previews
// comes from the writer's "; pen N" / "; change to pen N" comments (GRBL ignores comments).
// Everything else answers GRBL's own error numbers. Pure: no I/O, no time; the GRBL device feeds it
// one line at a time.
#pragma once
#include <string_view>
#include <vector>

#include "burin/gcode/profile.hpp"
#include "burin/sim/motion.hpp"

namespace burin::sim {

// GRBL 1.1 status codes (stable numbers: GRBL's own, see its doc/csv/error_codes_en_US.csv).
enum class GrblStatus : int {
  ok = 0,
  expected_command_letter = 1,
  bad_number_format = 2,
  invalid_statement = 3,  // unknown '$' command
  negative_value = 4,
  setting_disabled = 5,  // homing not enabled
  idle_error = 8,        // '$' command only valid when idle
  system_gc_lock = 9,    // G-code locked out during alarm
  overflow = 11,         // line longer than the 80-byte line buffer
  unsupported_command = 20,
  modal_group_violation = 21,
  undefined_feed_rate = 22,
  command_value_not_integer = 23,
  axis_command_conflict = 24,
  word_repeated = 25,
  no_axis_words = 26,
  invalid_line_number = 27,
  value_word_missing = 28,
  no_axis_words_in_plane = 32,
  invalid_target = 33,
  arc_radius_error = 34,
  no_offsets_in_plane = 35,
  unused_words = 36,
};
const char* describe(GrblStatus status);  // short English text, "unknown status" otherwise

class GcodeInterpreter {
 public:
  static constexpr int kLineBufferSize = 80;  // GRBL LINE_BUFFER_SIZE (bytes, incl. terminator)

  explicit GcodeInterpreter(const MachineProfile& profile);

  // Parses and executes one line (no terminator; spaces, case and comments as GRBL treats
  // them). On ok appends the planner blocks it produced to `out` (arcs as short segments) and
  // updates the modal state; on error changes nothing and appends nothing.
  GrblStatus execute(std::string_view line, long source_line, std::vector<Block>& out);

  void reset();  // power-on modal state; the position is kept (as GRBL keeps it across reset)
  Vec3 position() const { return m_.pos; }  // machine mm
  void set_position(Vec3 machine) { m_.pos = machine; }
  double feed() const { return m_.feed; }  // mm/min, modal F
  int spindle_s() const { return m_.spindle_s; }
  bool spindle_on() const { return m_.spindle_on; }
  bool pen_down() const { return pen_down_in(m_); }  // the profile's servo/Z threshold rule
  std::string parser_state() const;  // $G answer, e.g. "[GC:G0 G54 G17 G21 G90 G94 M5 ...]"

 private:
  struct Modal {
    Vec3 pos;        // machine mm
    Vec3 offset;     // G92 offset: work = machine - offset
    int motion = 0;  // 0..3 (G0..G3)
    bool inches = false, relative = false;
    double feed = 0;  // mm/min
    int spindle_s = 0;
    bool spindle_on = false;
  };
  bool pen_down_at(double z) const;
  bool pen_down_in(const Modal& m) const;
  const MachineProfile& profile_;
  Modal m_;
  int pen_ = 1;
};

}  // namespace burin::sim
