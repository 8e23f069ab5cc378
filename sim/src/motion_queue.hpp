// A planner queue executed in simulated time: trapezoid velocity profiles with GRBL-style
// junction speeds, so block durations (and therefore `ok` timing) follow feeds and acceleration.
#pragma once
#include <cstddef>
#include <deque>
#include <functional>

#include "burin/sim/motion.hpp"

namespace burin::sim {

struct MotionSettings {
  std::size_t capacity = 15;         // blocks (GRBL BLOCK_BUFFER_SIZE - 1)
  double acceleration = 500;         // mm/s^2
  double junction_deviation = 0.01;  // mm
  double units_per_mm = 1;           // HPGL: 40
  double speed = 1;                  // x real time, 0 = instant
};

class MotionQueue {
 public:
  explicit MotionQueue(MotionSettings s) : s_(s) {}
  bool full() const { return q_.size() >= s_.capacity; }
  bool empty() const { return q_.empty(); }
  std::size_t size() const { return q_.size(); }
  bool has_dwell() const;
  void push(const Block& b);
  // Runs blocks for the real time up to `now` (s); `done` gets each finished block.
  void advance(double now, const std::function<void(const Block&)>& done);
  // Drops every queued block; `done` gets the executing one cut at its current position.
  void clear(const std::function<void(const Block&)>& done);
  void set_hold(bool hold) { hold_ = hold; }
  // GRBL $120/$121 and $11 changed: blocks timed from now on use them.
  void set_limits(double acceleration, double junction_deviation) {
    s_.acceleration = acceleration;
    s_.junction_deviation = junction_deviation;
  }
  bool held() const { return hold_; }
  Vec3 position() const;    // current interpolated machine position
  double feed_now() const;  // mm/min of the executing block, 0 when stopped
  void set_position(Vec3 p) { rest_ = p; }

 private:
  double duration(const Block& b, double entry, double& exit) const;  // s of motion time
  double length_mm(const Block& b) const;
  void start_front();

  MotionSettings s_;
  std::deque<Block> q_;
  bool hold_ = false;
  bool started_ = false;                     // front block timed
  double front_total_ = 0, front_done_ = 0;  // s of motion time
  double exit_speed_ = 0;                    // mm/s at the end of the last started block
  double clock_ = -1;                        // s, real time up to which motion is accounted
  Vec3 rest_;                                // position when the queue is empty
};

}  // namespace burin::sim
