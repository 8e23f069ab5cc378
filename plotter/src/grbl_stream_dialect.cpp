// The GRBL dialect's streaming part: character counting (or send-response), resume by modal
// state replay.
#include "burin/plotter/grbl_streamer.hpp"
#include "burin/plotter/journal.hpp"
#include "burin/plotter/resume.hpp"
#include "streamer_parts.hpp"

namespace burin::plotter {
namespace {

class GrblStreamer final : public DialectStreamer {
 public:
  machine::Dialect dialect() const override { return machine::Dialect::grbl; }
  StreamReport stream(Port& port, const std::vector<machine::OutputLine>& lines,
                      const machine::MachineProfile& m, const StreamSettings& s,
                      const StreamHooks& hooks) const override {
    GrblOptions o;
    o.protocol = s.send_response ? GrblProtocol::send_response : GrblProtocol::character_counting;
    o.on_error = s.skip_errors ? ErrorPolicy::skip : ErrorPolicy::stop;
    o.rx_buffer = m.rx_buffer;
    o.rx_budget = s.rx_budget > 0 ? s.rx_budget : m.rx_budget;
    if (s.stall_ms > 0) o.stall_ms = s.stall_ms;
    o.path_tolerance_mm = s.path_tolerance_mm;
    o.status_period_ms = s.status_period_ms;
    o.unlock = s.unlock;
    o.pen_up = grbl_pen_up_line(m);
    o.first_line = s.first_line;
    if (s.first_line > 0) o.preamble = resume_preamble(lines, s.first_line, m);
    return stream_grbl(port, lines, o, hooks);
  }
  bool for_device(Port&, machine::MachineProfile&, std::string*) const override { return false; }
  std::size_t resume_line(const std::vector<machine::OutputLine>& lines,
                          std::size_t certain) const override {
    return plotter::resume_line(lines, certain);
  }
  std::vector<std::string> resume_preamble(const std::vector<machine::OutputLine>& lines,
                                           std::size_t first,
                                           const machine::MachineProfile& m) const override {
    return grbl_resume_preamble(lines, first, m);
  }
};

}  // namespace

const DialectStreamer& grbl_streamer() {
  static const GrblStreamer streamer;
  return streamer;
}

}  // namespace burin::plotter
