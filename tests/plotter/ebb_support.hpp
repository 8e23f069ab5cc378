// What the EBB end-to-end tests share: the step sums of a job file read by the reference's
// field order, and an EiBotBoard emulator on a pty (its device kept for inspection).
#pragma once
#include <array>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "burin/machine/profile.hpp"
#include "burin/sim/ebb_device.hpp"
#include "burin/sim/emulator.hpp"

namespace burin::test::ebb {

// A job file's lines read by the reference's field order (LM,Rate1,Steps1,Accel1,Rate2,Steps2,
// Accel2; SM,ms,Steps1,Steps2; SP,0 down / SP,1 up): per line, the command name, the motor
// step position and whether the pen is down once it has run.
struct JobLine {
  std::string name;
  std::array<long long, 2> end{0, 0};
  bool pen_down = false;
};
inline std::vector<JobLine> job_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<JobLine> out;
  JobLine at;
  for (std::string line; std::getline(in, line);) {
    std::vector<long long> f;
    std::stringstream w(line);
    std::string item;
    std::getline(w, at.name, ',');
    while (std::getline(w, item, ',')) f.push_back(std::atoll(item.c_str()));
    if (at.name == "LM" && f.size() >= 6) at.end[0] += f[1], at.end[1] += f[4];
    if (at.name == "SM" && f.size() >= 3) at.end[0] += f[1], at.end[1] += f[2];
    if (at.name == "SP" && !f.empty()) at.pen_down = f[0] == 0;
    out.push_back(at);
  }
  return out;
}
// Where the board must end: the sums of the move commands' steps.
inline std::array<long long, 2> job_end_steps(const std::string& path) {
  const std::vector<JobLine> lines = job_lines(path);
  return lines.empty() ? std::array<long long, 2>{0, 0} : lines.back().end;
}

struct Board {
  std::unique_ptr<burin::sim::Emulator> emu;
  burin::sim::EbbDevice* device = nullptr;
};

inline Board start_board(const burin::MachineProfile& m, const std::string& log,
                         burin::sim::Faults faults = {}, burin::sim::EbbDeviceConfig cfg = {},
                         const long long at[2] = nullptr) {
  cfg.steps_per_mm = m.ebb_steps_per_mm;
  auto dev = std::make_unique<burin::sim::EbbDevice>(m, faults, 0.0, cfg);
  if (at) dev->set_steps(int32_t(at[0]), int32_t(at[1]));
  Board b;
  b.device = dev.get();
  burin::sim::EmulatorOptions o;
  o.speed = 0;
  o.faults = faults;
  o.log_path = log;
  b.emu = burin::sim::Emulator::start(m, o, std::move(dev));
  return b;
}

}  // namespace burin::test::ebb
