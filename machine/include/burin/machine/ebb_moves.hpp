// The EBB's move vocabulary (docs/ebb.md, "Planner"): an LM move's integer Rate / Accel per
// motor from its steps, duration and end speeds, its text, and which move syntax a firmware
// version has. Shared by the planner (gcode) and the streamer's resume moves (plotter), so a
// move the host adds is set up exactly as a planned one.
#pragma once
#include <cstdint>
#include <string>

#include "burin/machine/ebb_profile.hpp"

namespace burin::machine {

inline constexpr double kEbbIsrHz = 25000;           // the board's step interrupt, ticks/s
inline constexpr double kEbbRateOne = 2147483648.0;  // 2^31: accumulator units of one step

// One LM move: LM,rate1,steps1,accel1,rate2,steps2,accel2,3 (both accumulators cleared).
struct EbbLm {
  int32_t steps[2] = {0, 0};
  int32_t rate[2] = {0, 0};
  int32_t accel[2] = {0, 0};
  uint32_t ticks = 0;
};

// The move of ds motor steps in `seconds`, the path speed going from v0 to v1 (any unit: only
// their ratio counts; both > 0 or one of them 0). Rates are raised where the firmware's own
// sum would leave a motor short of its steps, so a decelerating motor never stalls.
EbbLm ebb_lm(const long long ds[2], double seconds, double v0, double v1);
std::string ebb_lm_text(const EbbLm& move);

// "2.5.0" -> the syntax it has: LM from 2.7.0 on, SM before. An empty or unreadable version
// is taken as new (LM). *ok (if given) says whether the text was a version.
EbbMoves ebb_moves_of_firmware(const std::string& version, bool* ok = nullptr);

}  // namespace burin::machine
