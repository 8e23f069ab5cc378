#include "gcode_out.hpp"

#include <cstring>

#include "burin/base/number_chars.hpp"
#include "frames.hpp"

using namespace burin::core;  // the engine, the job and the wire frames

namespace burin::fw {

namespace {
using wire::GcodeStatus;

constexpr std::size_t align8(std::size_t n) {
  return (n + 7) / 8 * 8;
}

// Carves n objects of T, 8-aligned, from the memory left.
template <class T>
T* carve(std::uint8_t*& at, std::size_t n) {
  T* p = reinterpret_cast<T*>(at);
  at += align8(n * sizeof(T));
  return p;
}
}  // namespace

std::size_t GcodeOut::bytes_needed(const JobGcode& g) {
  const std::size_t n = g.mark_points;
  // The mark; spine, widths, arc lengths; offsets, margins, offset curve; directions, segment
  // lengths, arc lengths; one pass's stretches (2 n points, n pieces), each 8-aligned: what
  // begin() carves.
  return align8(n * sizeof(MarkPoint)) + align8(n * sizeof(Vec2)) * 3 + align8(n * 8) * 6 +
         align8(2 * n * sizeof(Vec2)) + align8(n * sizeof(pass_core::Piece));
}

GcodeStatus GcodeOut::begin(const JobGcode& g, std::uint8_t* memory, std::size_t bytes) {
  g_ = g;
  const std::size_t n = g.mark_points;
  if (bytes < bytes_needed(g)) return status_ = GcodeStatus::no_room;
  buffer_bytes_ = static_cast<std::uint32_t>(bytes_needed(g));
  std::uint8_t* at = memory;
  mark_.reset(carve<MarkPoint>(at, n), n);
  p_ = carve<Vec2>(at, n);
  w_ = carve<double>(at, n);
  s_ = carve<double>(at, n);
  scratch_.offsets = carve<double>(at, n);
  scratch_.f = carve<double>(at, n);
  scratch_.q = carve<Vec2>(at, n);
  scratch_.offset.dir = carve<Vec2>(at, n);
  scratch_.offset.seg = carve<double>(at, n);
  scratch_.offset.arc = carve<double>(at, n);
  pieces_.points = carve<Vec2>(at, 2 * n);
  pieces_.point_capacity = 2 * n;
  pieces_.pieces = carve<pass_core::Piece>(at, n);
  pieces_.piece_capacity = n;
  // bytes_needed() and the carving above must agree; never write past the reservation.
  if (static_cast<std::size_t>(at - memory) != bytes_needed(g))
    return status_ = GcodeStatus::no_room;
  text(g_.start);
  return status_;
}

void GcodeOut::text(const char* lines) {
  const std::size_t n = std::strlen(lines);
  if (n == 0 || status_ != GcodeStatus::ok) return;
  for (std::size_t i = 0; i < n; ++i)
    if (lines[i] == '\n') ++lines_;
  Frame f(wire::FrameType::gcode, nullptr, static_cast<std::uint32_t>(n + 1));
  f.bytes(reinterpret_cast<const std::uint8_t*>(lines), n);
  f.u8('\n');
  ++lines_;
}

void GcodeOut::send_line() {
  if (status_ != GcodeStatus::ok) return;
  if (line_.push_back('\n') != FixedStatus::ok) {
    status_ = GcodeStatus::line_too_long;
    return;
  }
  Frame f(wire::FrameType::gcode, nullptr, static_cast<std::uint32_t>(line_.size()));
  f.bytes(reinterpret_cast<const std::uint8_t*>(line_.data()), line_.size());
  line_.clear();
  ++lines_;
}

namespace {
// Appends a number with `decimals` fixed decimals, ended by the host writers' rule
// (burin/base/number_chars.hpp). The digits come from a scaled integer, not std::to_chars: the
// newlib build of to_chars for double adds 140 KB of code and reaches malloc, which traps here.
bool put_number(FixedVector<char>& out, double v, std::uint32_t decimals) {
  std::uint64_t scale = 1;
  for (std::uint32_t i = 0; i < decimals; ++i) scale *= 10;
  const bool negative = v < 0;
  const double a = (negative ? -v : v) * double(scale) + 0.5;
  if (!(a < 9.0e18) || decimals > 17) return false;
  std::uint64_t m = static_cast<std::uint64_t>(a);
  char digits[48];  // reversed: decimals, point, integer digits, sign
  int k = 0;
  for (std::uint32_t i = 0; i < decimals; ++i) digits[k++] = char('0' + m % 10), m /= 10;
  if (decimals > 0) digits[k++] = '.';
  do digits[k++] = char('0' + m % 10), m /= 10;
  while (m > 0);
  if (negative) digits[k++] = '-';
  char text[48];
  for (int i = 0; i < k; ++i) text[i] = digits[k - 1 - i];
  const char* end = trim_fixed(text, text + k);
  bool ok = true;
  for (const char* c = text; c != end; ++c) ok = ok && out.push_back(*c) == FixedStatus::ok;
  return ok;
}

bool put_text(FixedVector<char>& out, const char* t) {
  bool ok = true;
  for (; *t; ++t) ok = ok && out.push_back(*t) == FixedStatus::ok;
  return ok;
}
}  // namespace

void GcodeOut::move(const char* word, Vec2 sheet, double feed) {
  const Vec2 m = apply_affine(g_.machine, sheet);
  bool ok = put_text(line_, word) && put_text(line_, " X") && put_number(line_, m.x, g_.decimals) &&
            put_text(line_, " Y") && put_number(line_, m.y, g_.decimals);
  if (feed > 0) ok = ok && put_text(line_, " F") && put_number(line_, feed, 0);
  if (!ok) {
    line_.clear();
    status_ = GcodeStatus::line_too_long;
    return;
  }
  send_line();
}

void GcodeOut::begin_path() {
  path_points_ = 0;
}

void GcodeOut::point(Vec2 v) {
  if (path_points_++ == 0) {
    move(g_.rapid_travel ? "G0" : "G1", v, g_.rapid_travel ? 0 : g_.travel_feed);
    text(g_.pen_down);
    move("G1", v, g_.draw_feed);
  } else {
    move("G1", v, 0);
  }
}

void GcodeOut::end_path() {
  text(g_.pen_up);
}

void GcodeOut::draw_passes(std::size_t n, double w_max, bool follow_width) {
  const pass_core::SpineView view{p_, w_, s_, n};
  struct Sink {  // pass_core::Chain's pen-down paths, as lines
    GcodeOut& out;
    void begin() { out.begin_path(); }
    void point(Vec2 v) { out.point(v); }
    void end() { out.end_path(); }
  } sink{*this};
  // Cannot overflow within pass_core's bounds; a status if it does.
  if (!pass_core::chain_passes(view, w_max, g_.nib_width, g_.passes_option, scratch_, pieces_, sink,
                               follow_width))
    status_ = GcodeStatus::mark_too_long;
}

void GcodeOut::mark(const MarkView& m, bool passes_follow_width) {
  if (status_ != GcodeStatus::ok) return;
  if (m.count > longest_) longest_ = static_cast<std::uint32_t>(m.count);
  mark_.clear();
  for (std::size_t i = 0; i < m.count; ++i) {
    const Vec2 v = apply_affine(g_.place, {m.points[i].x, m.points[i].y});
    if (mark_.push_back({v.x, v.y, core::ink_width(m.points[i].width) * g_.width_scale}) !=
        FixedStatus::ok) {
      status_ = GcodeStatus::mark_too_long;
      return;
    }
  }
  const std::size_t n = pass_core::clean_spine(mark_.data(), mark_.size(), p_, w_, s_);
  if (n == 0) return;
  ++marks_;
  double w_max = 0;
  for (std::size_t i = 0; i < n; ++i) w_max = w_[i] > w_max ? w_[i] : w_max;
  if (n == 1 || !(w_max > 0)) {  // a dot, or no width data: the spine itself
    begin_path();
    for (std::size_t i = 0; i < n; ++i) point(p_[i]);
    end_path();
    return;
  }
  draw_passes(n, w_max, passes_follow_width);
}

GcodeStatus GcodeOut::finish() {
  text(g_.end);
  const std::uint32_t head[wire::coprocessor_field::count] = {
      static_cast<std::uint8_t>(status_), lines_, marks_, g_.mark_points, longest_, buffer_bytes_};
  const Frame f(wire::FrameType::coprocessor, head);
  return status_;
}

}  // namespace burin::fw
