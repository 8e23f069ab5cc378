// The GRBL dialect's machine part: G-code profile keys, the origin-corner mapping in mm, the
// machine travel as reach, and the one reader of bare G-code lines on the host side.
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "burin/base/error.hpp"
#include "burin/machine/output_line.hpp"
#include "burin/machine/profile.hpp"
#include "burin/machine/profile_reader.hpp"
#include "dialect_parts.hpp"

namespace burin::machine {
namespace {

// Scene mm -> paper-corner frame of the GRBL origin (still mm, axes into the paper).
Vec2 from_origin_corner(Vec2 p, Origin origin, const PaperProfile& paper) {
  switch (origin) {
    case Origin::top_left:
      return p;
    case Origin::bottom_left:
      return {p.x, paper.height - p.y};
    case Origin::top_right:
      return {paper.width - p.x, p.y};
    case Origin::bottom_right:
      return {paper.width - p.x, paper.height - p.y};
  }
  return p;
}

// One G-code word: letter and number as GRBL reads them after stripping comments.
struct Word {
  char letter;
  double value;
};

// The words of a line: spaces dropped, upper case, "(...)" and ";..." comments removed as
// GRBL's protocol loop removes them.
std::vector<Word> words_of(const std::string& line) {
  std::string s;
  bool paren = false;
  for (const char c : line) {
    if (paren) {
      paren = c != ')';
      continue;
    }
    if (c == '(') paren = true;
    if (c == ';') break;
    if (!paren && static_cast<unsigned char>(c) > ' ')
      s += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  std::vector<Word> words;
  for (std::size_t i = 0; i < s.size();) {
    const char letter = s[i++];
    // GRBL's read_float: sign, digits, one point; no exponent, no hex ("G0X5" is G0 X5).
    const std::size_t start = i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    bool digits = false, point = false;
    for (; i < s.size(); ++i) {
      if (std::isdigit(static_cast<unsigned char>(s[i])))
        digits = true;
      else if (s[i] == '.' && !point)
        point = true;
      else
        break;
    }
    if (!std::isalpha(static_cast<unsigned char>(letter)) || !digits) break;  // not G-code
    words.push_back({letter, std::strtod(s.substr(start, i - start).c_str(), nullptr)});
  }
  return words;
}

bool pen_down_at_s(const MachineProfile& m, double s) {
  return std::abs(s - m.servo_down) <= std::abs(s - m.servo_up);
}

class GrblMachine final : public MachineDialect {
 public:
  Dialect dialect() const override { return Dialect::grbl; }
  const char* key() const override { return "grbl"; }
  const char* language() const override { return "G-code"; }
  const char* device_name() const override { return "GRBL 1.1h"; }
  const char* write_command() const override { return "gcode"; }
  const char* default_profile() const override { return "generic-grbl-servo"; }
  std::vector<std::string> file_suffixes() const override {
    return {".gcode", ".nc", ".ngc", ".g", ".GCODE", ".NC"};
  }
  const char* write_description() const override {
    return "Hatch a scene, plan pen paths, write GRBL G-code";
  }
  const char* write_examples() const override {
    return "Examples:\n"
           "  burin gcode configs/scenes/default.json -o out.gcode\n"
           "  burin gcode scene.json -o out.gcode --machine grbl-z-axis --paper A3 --passes 1\n"
           "  burin gcode scene.json -o out.gcode --machine my-plotter.toml --no-optimize\n"
           "  burin gcode brush.json -o out.gcode --machine grbl-z-axis --pressure\n"
           "  burin gcode landscape.svg -o out.gcode --paper A4 --center   # turned to fit\n"
           "  burin gcode scene.json -o out.gcode --paper Letter --fit --margin 15\n"
           "A plot larger than the paper or the machine's travel is refused, saying by how much\n"
           "and which layout option would make it fit (docs/layout.md).";
  }
  std::string device_error(int code) const override { return "error:" + std::to_string(code); }

  void read_keys(ProfileReader& r, MachineProfile& m) const override {
    r.boolean("rapid_travel", m.rapid_travel);
    r.choice("pen_lift", m.pen_lift, {{"servo", PenLift::servo}, {"z-axis", PenLift::z_axis}});
    r.integer("servo_up", m.servo_up, 0, 100000);
    r.integer("servo_down", m.servo_down, 0, 100000);
    r.number("z_up", Unit::length, m.z_up, -1000, 1000);
    r.number("z_down", Unit::length, m.z_down, -1000, 1000);
    r.number("z_feed", Unit::speed, m.z_feed, 1, 1e6);
    r.boolean("z_pressure", m.z_pressure);
    r.number("z_max_depth", Unit::length, m.z_max_depth, -1000, 1000);
    r.integer("rx_budget", m.rx_budget, 0, 1 << 20);
  }
  void read_paper_keys(ProfileReader&, PaperProfile&) const override {}
  void check_profile(const MachineProfile& m) const override {
    if (m.z_pressure && m.pen_lift != PenLift::z_axis)
      throw InputError(m.source, "machine.z_pressure", "needs pen_lift = \"z-axis\"");
  }
  void complete_paper(PaperProfile&, const MachineProfile&) const override {}

  // The paper's corner named by `origin` sits at machine zero, axes pointing into the paper;
  // flip_x / flip_y negate an axis (machines homed at max with negative work space); then
  // offset_x / offset_y are added.
  Vec2 to_machine(Vec2 s, const MachineProfile& m, const PaperProfile& paper) const override {
    Vec2 p = from_origin_corner(s, m.origin, paper);
    if (m.flip_x) p.x = -p.x;
    if (m.flip_y) p.y = -p.y;
    return {p.x + m.offset_x, p.y + m.offset_y};
  }
  Vec2 to_scene(Vec2 u, const MachineProfile& m, const PaperProfile& paper) const override {
    Vec2 p{u.x - m.offset_x, u.y - m.offset_y};
    if (m.flip_x) p.x = -p.x;
    if (m.flip_y) p.y = -p.y;
    return from_origin_corner(p, m.origin, paper);  // each corner mapping is its own inverse
  }
  Vec2 home(const MachineProfile&, const PaperProfile&) const override { return {0, 0}; }
  // Machine travel is [0, travel] per axis, or [-travel, 0] for a flipped axis.
  MachineBox reach(const MachineProfile& m, const PaperProfile&) const override {
    MachineBox b{{0, 0}, {m.travel_x, m.travel_y}};
    if (m.flip_x) b.lo.x = -m.travel_x, b.hi.x = 0;
    if (m.flip_y) b.lo.y = -m.travel_y, b.hi.y = 0;
    return b;
  }
  double units_per_mm() const override { return 1; }

  // G4 dwell and M0/M1/M2/M30 program flow synchronise in GRBL (protocol_buffer_synchronize)
  // before their ok. M3/M4/M5 do too on a real GRBL, but not in laser mode nor in burin's
  // simulator, so they are not trusted: the writers follow every pen lift with a G4 dwell.
  LineMeaning read_line(const std::string& text, const MachineProfile& m,
                        ReadState& state) const override {
    LineMeaning out;
    out.known = true;
    bool has_x = false, has_y = false, dwell = false;
    double x = 0, y = 0;  // as written: the modes of the whole line apply (GRBL's modal groups)
    // A jog moves without being G-code; the reader does not follow one.
    if (text.starts_with("$J=")) out.path_lost = true;
    for (const Word& w : words_of(text)) {
      const bool whole = w.value == std::floor(w.value) && std::abs(w.value) < 1e6;
      const int code = whole ? static_cast<int>(w.value) : -1;
      switch (w.letter) {
        case 'G':
          if (code == 0 || code == 1) {
            out.motion = code == 0 ? Motion::rapid : Motion::linear;
            state.rapid = code == 0, state.motion_known = true;
          }
          if (code == 4) dwell = out.synchronises = true;
          if (code == 20 || code == 21) state.mm_per_unit = code == 20 ? 25.4 : 1;
          if (code == 90 || code == 91) state.relative = code == 91;
          {
            // Arcs, homing (G28/G30 and .1), probing (G38.x), machine coordinates (G53),
            // coordinate offsets (G10, G92 and .x): positions the reader does not follow.
            const double major = std::floor(w.value + 1e-9);
            for (const double lost : {2.0, 3.0, 10.0, 28.0, 30.0, 38.0, 53.0, 92.0})
              out.path_lost = out.path_lost || major == lost;
          }
          break;
        case 'M':
          // A program pause is where the operator may change pens (which one is not said).
          if (code == 0 || code == 1) {
            out.pause = out.synchronises = true;
            out.pen_action = PenAction::select;
          }
          if (code == 2 || code == 30) out.synchronises = true;
          if (code == 5) out.pen_action = PenAction::up;
          if (code == 3 && out.pen_action == PenAction::none) out.pen_action = PenAction::down;
          break;
        case 'S':
          if (out.pen_action == PenAction::down && !pen_down_at_s(m, w.value))
            out.pen_action = PenAction::up;
          break;
        case 'P':
          if (dwell) out.dwell_seconds = std::max(0.0, w.value);
          break;
        case 'F':
          out.feed = w.value;
          break;
        case 'X':
          x = w.value, has_x = true;
          break;
        case 'Y':
          y = w.value, has_y = true;
          break;
        case 'Z':
          out.has_z = true, out.z = w.value;
          break;
        default:
          break;
      }
    }
    if (has_x || has_y) {
      Vec2 to = state.at;
      const double u = state.mm_per_unit;
      if (has_x) to.x = state.relative ? to.x + x * u : x * u;
      if (has_y) to.y = state.relative ? to.y + y * u : y * u;
      state.x_known = state.x_known || (has_x && !state.relative);
      state.y_known = state.y_known || (has_y && !state.relative);
      out.moves.push_back(to);
      state.at = to, state.at_known = true;
    }
    out.target_known = state.x_known && state.y_known;
    if ((has_x || has_y || out.has_z) && out.motion == Motion::none && state.motion_known)
      out.motion = state.rapid ? Motion::rapid : Motion::linear;
    if (out.has_z && m.pen_lift == PenLift::z_axis)
      out.pen_action =
          std::abs(out.z - m.z_down) <= std::abs(out.z - m.z_up) ? PenAction::down : PenAction::up;
    out.pen = state.pen;
    return out;
  }
};

}  // namespace

const MachineDialect& grbl_machine() {
  static const GrblMachine dialect;
  return dialect;
}

}  // namespace burin::machine
