#include "burin/plotter/resume.hpp"

#include "burin/base/number_format.hpp"

namespace burin::plotter {

namespace {

using machine::LineMeaning;
using machine::Motion;
using machine::PenAction;

// Numbers as the writers spell them: fixed decimals, trailing zeros dropped. Six decimals hold
// every profile's `decimals` exactly, so a value reads back as it was written.
std::string number(double v) {
  return format_fixed(v, 6);
}

// The meaning of lines[0..first), each read by the dialect's reader if it carries none.
template <class Each>
void fold(const std::vector<machine::OutputLine>& lines, std::size_t first,
          machine::Dialect dialect, Each each) {
  machine::MachineProfile reader_profile;
  reader_profile.dialect = dialect;
  machine::ReadState state;
  for (std::size_t i = 0; i < first && i < lines.size(); ++i)
    each(machine::meaning_of(lines[i], reader_profile, state));
}

}  // namespace

std::string grbl_pen_up_line(const machine::MachineProfile& m) {
  if (m.pen_lift == machine::PenLift::z_axis) return "G0 Z" + format_fixed(m.z_up, m.decimals);
  return m.servo_up == 0 ? "M5" : "M3 S" + std::to_string(m.servo_up);
}

std::vector<std::string> grbl_resume_preamble(const std::vector<machine::OutputLine>& lines,
                                              std::size_t first, const machine::MachineProfile& m) {
  const std::string dwell = m.pen_up_delay > 0 ? "G4 P" + format_fixed(m.pen_up_delay, 3) : "";
  return grbl_resume_preamble(lines, first, grbl_pen_up_line(m), dwell);
}

std::vector<std::string> grbl_resume_preamble(const std::vector<machine::OutputLine>& lines,
                                              std::size_t first, const std::string& pen_up,
                                              const std::string& pen_up_dwell) {
  Vec2 at;
  bool at_known = false;
  Motion motion = Motion::none;
  double feed = 0;
  fold(lines, first, machine::Dialect::grbl, [&](const LineMeaning& k) {
    if (!k.moves.empty()) at = k.moves.back(), at_known = true;
    if (k.motion != Motion::none) motion = k.motion;
    if (k.feed > 0) feed = k.feed;
  });
  std::vector<std::string> out = {"G21", "G90", pen_up};
  if (!pen_up_dwell.empty()) out.push_back(pen_up_dwell);
  // The pen-up line may itself be a Z move: the XY move comes after it, pen already up.
  if (at_known) out.push_back("G0 X" + number(at.x) + " Y" + number(at.y));
  if (feed > 0) out.push_back("G1 F" + number(feed));
  if (motion == Motion::rapid || (motion == Motion::none && feed > 0)) out.push_back("G0");
  if (motion == Motion::linear && feed <= 0) out.push_back("G1");
  return out;
}

std::vector<std::string> hpgl_resume_preamble(const std::vector<machine::OutputLine>& lines,
                                              std::size_t first) {
  int pen = -1;
  double feed = 0;
  fold(lines, first, machine::Dialect::hpgl, [&](const LineMeaning& k) {
    if (k.pen_action == PenAction::select) pen = k.pen;
    if (k.feed > 0) feed = k.feed;
  });
  std::vector<std::string> out = {"IN;"};
  if (pen >= 0) out.push_back("SP" + std::to_string(pen) + ";");
  if (feed > 0) out.push_back("VS" + number(feed / 600) + ";");  // mm/min -> cm/s
  out.push_back("PU;");
  return out;
}

}  // namespace burin::plotter
