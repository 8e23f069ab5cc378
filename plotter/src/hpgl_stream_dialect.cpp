// The HP-GL dialect's streaming part: the port's handshake or ESC.B polling, resume by
// re-selecting pen and velocity.
#include "burin/plotter/hpgl_streamer.hpp"
#include "burin/plotter/journal.hpp"
#include "burin/plotter/resume.hpp"
#include "streamer_parts.hpp"

namespace burin::plotter {
namespace {

class HpglStreamer final : public DialectStreamer {
 public:
  machine::Dialect dialect() const override { return machine::Dialect::hpgl; }
  StreamReport stream(Port& port, const std::vector<machine::OutputLine>& lines,
                      const machine::MachineProfile& m, const StreamSettings& s,
                      const StreamHooks& hooks) const override {
    HpglOptions o;
    // No handshake on the line: ESC.B pacing is the only way that cannot overflow the plotter.
    o.flow = s.flow == machine::Flow::none ? HpglFlow::esc_b_polling : HpglFlow::port_flow_control;
    if (s.stall_ms > 0) o.stall_ms = s.stall_ms;
    o.first_line = s.first_line;
    if (s.first_line > 0) o.preamble = resume_preamble(lines, s.first_line, m);
    return stream_hpgl(port, lines, o, hooks);
  }
  bool for_device(Port&, machine::MachineProfile&, std::string*) const override { return false; }
  std::size_t resume_line(const std::vector<machine::OutputLine>& lines,
                          std::size_t certain) const override {
    return plotter::resume_line(lines, certain);
  }
  std::vector<std::string> resume_preamble(const std::vector<machine::OutputLine>& lines,
                                           std::size_t first,
                                           const machine::MachineProfile&) const override {
    return hpgl_resume_preamble(lines, first);
  }
};

}  // namespace

const DialectStreamer& hpgl_streamer() {
  static const HpglStreamer streamer;
  return streamer;
}

}  // namespace burin::plotter
