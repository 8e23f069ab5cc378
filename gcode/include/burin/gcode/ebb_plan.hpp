// Motion planning for EiBotBoard plotters (AxiDraw, NextDraw, EggBot) on the host: pen paths in
// machine mm become constant-acceleration trapezoids (triangles where a segment is too short to
// reach its speed), cornering at junction-deviation speeds, pen-up and pen-down with their own
// limits, emitted as the board's integer LM moves (or SM moves for firmware before 2.7).
//
// Steps: motor 1 = (x + y) x steps_per_mm, motor 2 = (x - y) x steps_per_mm, each vertex
// rounded from its absolute position, so the sub-step remainder carries from move to move and
// the final step position is the plan's to the step.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "burin/base/geometry.hpp"
#include "burin/gcode/penpath.hpp"
#include "burin/machine/ebb_moves.hpp"

namespace burin::gcode::ebb {

inline constexpr double kIsrHz = machine::kEbbIsrHz;      // the board's step interrupt, ticks/s
inline constexpr double kRateOne = machine::kEbbRateOne;  // 2^31: accumulator units of one step
inline constexpr double kMaxStepHz = 24000;  // planned motor step rate ceiling (ISR is 25 kHz)

// Motion limits for one pen state.
struct SpeedLimits {
  double speed = 100;          // mm/s along the path
  double acceleration = 1000;  // mm/s^2
};

struct EbbLimits {
  double steps_per_mm = 80;  // per motor, at 16x microstepping
  SpeedLimits pen_down{100, 1000};
  SpeedLimits pen_up{200, 2000};
  double junction_deviation = 0.01;  // mm: cornering speed as GRBL's $11
  double min_move_s = 0.004;         // shorter phases merge (the board's sustained LM rate)
  double merge_tolerance = 0.02;     // mm a merged move's chord may pass beside a corner
  double sm_chunk_s = 0.01;  // SM fallback: accelerating phases cut into steps of this length
  int pen_up_ms = 150;       // SP,1 delay: the servo's lift time before the next move
  int pen_down_ms = 150;     // SP,0 delay: drop and settle
};

// A polyline the pen follows, machine mm, with the pen up (travel) or down (drawing).
struct PlanPath {
  std::vector<Vec2> points;
  bool pen_down = false;
  int mark = -1;  // the mark it draws (-1: travel between marks)
};

// One queued motion-FIFO command: an LM move (Rate/Steps/Accel per motor, accumulators cleared
// at its start), for old firmware an SM move of duration_ms, or a pen change (SP) whose delay
// holds the next command for duration_ms.
struct EbbMove {
  enum class Kind : unsigned char { motion, pen };
  Kind kind = Kind::motion;
  int32_t steps[2] = {0, 0};  // signed motor steps
  int32_t rate[2] = {0, 0};   // LM Rate (positive; direction is the sign of Steps)
  int32_t accel[2] = {0, 0};  // LM Accel
  uint32_t ticks = 0;         // planned ISR ticks (40 us)
  uint32_t duration_ms = 0;   // SM moves and pen changes
  bool pen_down = false;      // motion: drawn with the pen down; pen: the pen goes down
  int path = -1;              // index into the plan's input
};

struct EbbPlan {
  std::vector<EbbMove> moves;
  long long end_steps[2] = {0, 0};  // motor step position after the last move
  double seconds = 0;               // planned duration: moves and pen delays
  bool pen_down_at_end = false;
};

enum class MoveSyntax { lm, sm };  // LM for firmware >= 2.7.0, SM before

// Plans the paths in order, starting with the pen up at motor step position `start`. A path
// that does not begin where the pen is gets a pen-up move there first; pen changes become SP
// commands. Ends with the pen up. Throws InputError on a non-finite coordinate.
EbbPlan plan_ebb_motion(const std::vector<PlanPath>& paths, const EbbLimits& limits,
                        MoveSyntax syntax, const long long start[2]);

// The command text ("LM,r1,s1,a1,r2,s2,a2,3", "SM,ms,s1,s2", "SP,1,150").
std::string move_command(const EbbMove& move, MoveSyntax syntax);

// A job as the board receives it: setup lines, then one line per planned move, with the
// motor step position after each line and whether the pen is down while it runs.
struct EbbJob {
  std::vector<std::string> lines;
  std::vector<std::array<long long, 2>> end_steps;
  std::vector<bool> pen_down;  // during the line (pen lines: after it)
};
EbbJob ebb_job(const EbbPlan& plan, const std::vector<std::string>& setup, MoveSyntax syntax,
               const long long start[2]);

// What a resumed session sends first, and the job line it then continues with: the pen up, a
// pen-up move from where the board is (`board`, its QS) to where line `first` begins, the pen
// down if that line draws. If the board stopped inside drawing line `first` (on its segment),
// that line's remainder is drawn from there instead, so nothing is drawn twice.
struct EbbResume {
  std::vector<std::string> lines;
  std::size_t first_line = 0;
};
EbbResume ebb_resume(const EbbJob& job, std::size_t first, const long long board[2],
                     const long long start[2], const EbbLimits& limits, MoveSyntax syntax);

// The pen-down paths of a planned job (paper mm, origin top-left, y down: the AxiDraw's own
// axes from its home corner) as planner input; a joined path keeps the pen down and draws the
// short connection from the path before.
std::vector<PlanPath> ebb_paths(const Plan& plan);

// Motor steps of a machine position (mm), rounded.
void motor_steps(Vec2 mm, double steps_per_mm, long long out[2]);

}  // namespace burin::gcode::ebb
