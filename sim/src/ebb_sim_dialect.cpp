// The EBB dialect's simulator part (docs/ebb.md): the EiBotBoard emulator, and a whole EBB
// program read by its motor steps (LM / SM / XM moves, SP pen changes) for `burin preview`.
#include <cmath>
#include <cstdlib>

#include "burin/sim/ebb_device.hpp"
#include "sim_parts.hpp"

namespace burin::sim {
namespace {

// The fields after a command's name ("LM,1,2,3" -> 1, 2, 3); false if one is not a number.
bool numbers(const std::string& line, std::vector<long long>& out) {
  out.clear();
  std::size_t p = line.find(',');
  while (p != std::string::npos) {
    const char* s = line.c_str() + p + 1;
    char* end = nullptr;
    out.push_back(std::strtoll(s, &end, 10));
    if (end == s) return false;
    p = line.find(',', p + 1);
  }
  return true;
}

class EbbSim final : public DialectSim {
 public:
  machine::Dialect dialect() const override { return machine::Dialect::ebb; }

  Interpretation interpret(std::string_view text, const MachineProfile& m,
                           const std::vector<int>&) const override {
    Interpretation out;
    const double spm = m.ebb_steps_per_mm;
    long long at[2] = {0, 0};
    bool down = false;
    long n = 0;
    std::vector<long long> f;
    // The board ends a command at CR; job files end lines with LF (or CR LF).
    std::string all;
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] != '\r')
        all += text[i];
      else if (i + 1 == text.size() || text[i + 1] != '\n')
        all += '\n';
    for (std::string line : split_lines(all)) {
      ++n;
      while (!line.empty() && line.back() == ' ') line.pop_back();
      if (line.empty()) continue;
      std::string name = line.substr(0, line.find(','));
      for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
      if (!numbers(line, f)) return fail(out, n, 2, "a parameter is not a number");
      long long d[2] = {0, 0};
      if (name == "LM") {
        if (f.size() < 6) return fail(out, n, 4, "missing parameter(s)");
        d[0] = f[1], d[1] = f[4];
      } else if (name == "SM" || name == "XM") {
        if (f.size() < 3) return fail(out, n, 4, "missing parameter(s)");
        d[0] = name == "SM" ? f[1] : f[1] + f[2];
        d[1] = name == "SM" ? f[2] : f[1] - f[2];
      } else if (name == "SP") {
        if (f.empty()) return fail(out, n, 4, "missing parameter(s)");
        down = f[0] == 0;
        continue;
      } else if (name == "LT" || name == "L3" || name == "T3" || name == "HM") {
        // Their step counts come from the ISR's run (or the board's position), not the text.
        return fail(out, n, 8, "LT / L3 / T3 / HM moves are not read by the program interpreter");
      } else {
        continue;  // set-up and queries draw nothing
      }
      ExecutedMove mv;
      mv.source_line = n;
      mv.pen_down = down;
      mv.from = {double(at[0] + at[1]) / (2 * spm), double(at[0] - at[1]) / (2 * spm)};
      at[0] += d[0], at[1] += d[1];
      mv.to = {double(at[0] + at[1]) / (2 * spm), double(at[0] - at[1]) / (2 * spm)};
      out.moves.push_back(mv);
    }
    return out;
  }

  std::unique_ptr<Device> make_device(const MachineProfile& m, const Faults& faults, double speed,
                                      const std::vector<int>&) const override {
    EbbDeviceConfig cfg;
    cfg.steps_per_mm = m.ebb_steps_per_mm;
    if (!m.ebb_firmware.empty()) cfg.firmware = m.ebb_firmware;  // an older board
    cfg.button_at = faults.button_at;
    cfg.power_loss_at = faults.power_loss_at;
    return std::make_unique<EbbDevice>(m, faults, speed, cfg);
  }

 private:
  static Interpretation& fail(Interpretation& out, long line, int code, const char* text) {
    out.error_line = line;
    out.error_code = code;
    out.error_text = text;
    return out;
  }
};

}  // namespace

const DialectSim& ebb_sim() {
  static const EbbSim sim;
  return sim;
}

}  // namespace burin::sim
