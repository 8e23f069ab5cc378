// The EBB dialect's machine part (AxiDraw, NextDraw, EggBot; docs/ebb.md): machine mm from
// the home corner (top-left, y down: the AxiDraw's own axes), the travel as reach, and the one
// reader of bare EBB command lines on the host side (LM / SM moves by their motor steps,
// motor 1 = (x + y) x steps_per_mm, motor 2 = (x - y) x steps_per_mm).
#include <cmath>
#include <cstdlib>

#include "burin/base/error.hpp"
#include "burin/machine/ebb_moves.hpp"
#include "burin/machine/output_line.hpp"
#include "burin/machine/profile.hpp"
#include "burin/machine/profile_reader.hpp"
#include "dialect_parts.hpp"

namespace burin::machine {
namespace {

// The comma-separated fields of a command ("LM,100,20,0,..."): name first, upper-cased.
std::vector<std::string> fields(const std::string& text) {
  std::vector<std::string> out(1);
  for (char c : text) {
    if (c == ',')
      out.emplace_back();
    else if (c != '\r' && c != ' ')
      out.back() += c;
  }
  for (char& c : out[0]) c = char(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

long field(const std::vector<std::string>& f, std::size_t i) {
  return i < f.size() ? std::strtol(f[i].c_str(), nullptr, 10) : 0;
}

class EbbMachine final : public MachineDialect {
 public:
  Dialect dialect() const override { return Dialect::ebb; }
  const char* key() const override { return "ebb"; }
  const char* language() const override { return "EBB"; }
  const char* device_name() const override { return "EiBotBoard 3.0.2"; }
  const char* write_command() const override { return "ebb"; }
  const char* default_profile() const override { return "axidraw-v3"; }
  std::vector<std::string> file_suffixes() const override { return {".ebb", ".EBB"}; }
  const char* write_description() const override {
    return "Hatch a scene, plan the motion, write EBB step moves for AxiDraw / NextDraw plotters";
  }
  const char* write_examples() const override {
    return "Examples:\n"
           "  burin ebb configs/scenes/default.json -o out.ebb           # AxiDraw V3, A4\n"
           "  burin ebb scene.json -o out.ebb --machine axidraw-v3-a3 --paper A3-landscape\n"
           "  burin ebb scene.json -o out.ebb --machine axidraw-se-a3 --center --fit";
  }
  std::string device_error(int code) const override { return "EBB error !" + std::to_string(code); }

  void read_keys(ProfileReader& r, MachineProfile& m) const override {
    r.number("ebb_steps_per_mm", Unit::length, m.ebb_steps_per_mm, 1, 10000);
    r.integer("ebb_microstepping", m.ebb_microstepping, 1, 16);
    r.number("ebb_pen_up_acceleration", Unit::acceleration, m.ebb_pen_up_acceleration, 1, 1e6);
    r.integer("ebb_servo_up", m.ebb_servo_up, 1, 65535);
    r.integer("ebb_servo_down", m.ebb_servo_down, 1, 65535);
    r.integer("ebb_servo_rate_up", m.ebb_servo_rate_up, 0, 65535);
    r.integer("ebb_servo_rate_down", m.ebb_servo_rate_down, 0, 65535);
    r.integer("ebb_fifo_depth", m.ebb_fifo_depth, 1, 32);
    r.number("ebb_min_move", Unit::time, m.ebb_min_move, 0, 1);
    r.choice("ebb_moves", m.ebb_moves, {{"lm", EbbMoves::lm}, {"sm", EbbMoves::sm}});
    r.string("ebb_firmware", m.ebb_firmware);
    if (!m.ebb_firmware.empty()) {
      bool ok = false;
      m.ebb_moves = ebb_moves_of_firmware(m.ebb_firmware, &ok);
      if (!ok)
        r.fail("ebb_firmware",
               "expected a firmware version such as \"2.5.0\", got \"" + m.ebb_firmware + "\"");
    }
  }
  void read_paper_keys(ProfileReader&, PaperProfile&) const override {}
  void check_profile(const MachineProfile& m) const override {
    if (m.origin != Origin::top_left || m.flip_x || m.flip_y)
      throw InputError(m.source, "machine.origin",
                       "an ebb machine's axes are its home corner's: expected origin = "
                       "\"top-left\" and no flip_x / flip_y");
    if (m.ebb_microstepping != 16 && m.ebb_microstepping != 8 && m.ebb_microstepping != 4 &&
        m.ebb_microstepping != 2 && m.ebb_microstepping != 1)
      throw InputError(m.source, "machine.ebb_microstepping", "expected 16, 8, 4, 2 or 1");
    if (m.ebb_servo_up == m.ebb_servo_down)
      throw InputError(m.source, "machine.ebb_servo_down",
                       "equals ebb_servo_up: the pen would never lift; expected two different "
                       "pulse widths");
  }
  void complete_paper(PaperProfile&, const MachineProfile&) const override {}

  Vec2 to_machine(Vec2 s, const MachineProfile& m, const PaperProfile&) const override {
    return {s.x + m.offset_x, s.y + m.offset_y};
  }
  Vec2 to_scene(Vec2 u, const MachineProfile& m, const PaperProfile&) const override {
    return {u.x - m.offset_x, u.y - m.offset_y};
  }
  Vec2 home(const MachineProfile&, const PaperProfile&) const override { return {0, 0}; }
  MachineBox reach(const MachineProfile& m, const PaperProfile&) const override {
    return {{0, 0}, {m.travel_x, m.travel_y}};
  }
  double units_per_mm() const override { return 1; }

  // LM / LT / SM / XM move the motors by their Steps fields; SP is the pen with its delay.
  // Positions are carried in motor steps through state.at (mm, exact to the step).
  LineMeaning read_line(const std::string& text, const MachineProfile& m,
                        ReadState& state) const override {
    LineMeaning out;
    out.known = true;
    out.pen = 1;
    const std::vector<std::string> f = fields(text);
    const std::string& op = f[0];
    long d1 = 0, d2 = 0;
    bool move = false;
    if (op == "LM") {
      d1 = field(f, 2), d2 = field(f, 5), move = true;
    } else if (op == "SM") {
      d1 = field(f, 2), d2 = field(f, 3), move = true;
    } else if (op == "XM") {  // XM,duration,A,B: motor 1 = A + B, motor 2 = A - B
      const long a = field(f, 2), b = field(f, 3);
      d1 = a + b, d2 = a - b, move = true;
    } else if (op == "SP") {
      out.pen_action = field(f, 1) == 0 ? PenAction::down : PenAction::up;
      state.rapid = out.pen_action == PenAction::up;
      out.dwell_seconds = f.size() > 2 ? double(field(f, 2)) / 1000 : 0;
    } else if (op == "ES" || op == "HM") {
      out.synchronises = true;
    }
    if (move) {
      const double spm = m.ebb_steps_per_mm;
      long long s1 = std::llround((state.at.x + state.at.y) * spm) + d1;
      long long s2 = std::llround((state.at.x - state.at.y) * spm) + d2;
      state.at = {double(s1 + s2) / (2 * spm), double(s1 - s2) / (2 * spm)};
      state.at_known = true;
      out.moves.push_back(state.at);
      out.motion = state.rapid ? Motion::rapid : Motion::linear;
    }
    return out;
  }
};

}  // namespace

const MachineDialect& ebb_machine() {
  static const EbbMachine dialect;
  return dialect;
}

}  // namespace burin::machine
