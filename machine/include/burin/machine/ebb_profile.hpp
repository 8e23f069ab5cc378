// The EBB part of a machine profile (AxiDraw, NextDraw, EggBot; docs/ebb.md): the motors'
// step resolution, the pen servo, the pen-up acceleration (pen-down uses the common
// `acceleration`; the speeds are the common draw_feed / travel_feed), the motion FIFO and the
// move syntax. Read by the EBB dialect (machine/src/ebb_machine.cpp).
#pragma once
#include <string>

namespace burin::machine {

enum class EbbMoves { lm, sm };  // LM moves (firmware >= 2.7.0) or SM moves (older boards)

struct EbbProfilePart {
  double ebb_steps_per_mm = 80;           // per motor at ebb_microstepping
  int ebb_microstepping = 16;             // EM,<code>: 16x is EM,1,1
  double ebb_pen_up_acceleration = 2000;  // mm/s^2, pen-up travel
  int ebb_servo_up = 16000;               // SC,4: pen-up pulse, 83.3 ns units
  int ebb_servo_down = 12000;             // SC,5: pen-down pulse
  int ebb_servo_rate_up = 4000;           // SC,11: pulse units per 24 ms servo period
  int ebb_servo_rate_down = 4000;         // SC,12
  int ebb_fifo_depth = 16;                // CU,4 request on firmware >= 3.0
  double ebb_min_move = 0.004;            // s: shorter phases merge (sustained LM rate)
  EbbMoves ebb_moves = EbbMoves::lm;
  // The board's firmware version ("2.5.0") a job file is written for; when set it decides
  // ebb_moves (SM before 2.7.0). A streamed job asks the board (V) instead, and the built-in
  // emulator reports this version.
  std::string ebb_firmware;
};

}  // namespace burin::machine
