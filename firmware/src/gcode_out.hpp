// The G-code co-processor (docs/firmware.md, "G-code co-processor"): each finished mark, as the
// engine hands it over, is placed on the sheet, split into the passes of the job's nib by the
// host's own pass maths (burin/gcode/pass_core.hpp) and written as GRBL lines in 'G' frames.
// Marks go out in the engine's order: no travel optimisation on the MCU. All buffers are carved
// from caller memory sized from the job (mark_points); exhaustion is a GcodeStatus.
#pragma once
#include <cstddef>
#include <cstdint>

#include "burin/base/fixed_vector.hpp"
#include "burin/base/vec2.hpp"
#include "burin/core/ink_width.hpp"
#include "burin/core/job.hpp"
#include "burin/core/mark_view.hpp"
#include "burin/core/wire.hpp"
#include "burin/gcode/pass_core.hpp"

namespace burin::fw {

class GcodeOut {
 public:
  // Bytes of pass buffers a job's section asks for (8-aligned).
  static std::size_t bytes_needed(const core::JobGcode& g);
  // Carves the buffers from [memory, memory + bytes) and sends the start lines.
  core::wire::GcodeStatus begin(const core::JobGcode& g, std::uint8_t* memory, std::size_t bytes);
  // Nothing once a status other than ok is set. `passes_follow_width`: the mark's shape's flag
  // (ShapeView::passes_follow_width), as the host planner reads it from Mark.
  void mark(const core::MarkView& m, bool passes_follow_width);
  // Sends the end lines (when ok) and the 'C' frame; returns the status.
  core::wire::GcodeStatus finish();

 private:
  // A pen-down path: travel and pen down before its first point, G1 to every point, pen up.
  void begin_path();
  void point(Vec2 sheet);
  void end_path();
  void draw_passes(std::size_t n, double w_max, bool follow_width);
  void text(const char* lines);                          // profile lines, as they are
  void move(const char* word, Vec2 sheet, double feed);  // one G0/G1 line
  void send_line();

  core::JobGcode g_;
  core::wire::GcodeStatus status_ = core::wire::GcodeStatus::ok;
  FixedVector<core::MarkPoint> mark_;  // the mark on the sheet
  Vec2* p_ = nullptr;                  // spine
  double *w_ = nullptr, *s_ = nullptr;
  pass_core::PassScratch scratch_{};
  pass_core::PassPieces pieces_{nullptr, 0, nullptr, 0};
  StaticVector<char, core::wire::kGcodeMaxLine + 1> line_;  // one line and its '\n'
  std::size_t path_points_ = 0;
  std::uint32_t lines_ = 0, marks_ = 0, longest_ = 0, buffer_bytes_ = 0;
};

}  // namespace burin::fw
