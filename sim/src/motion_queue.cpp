#include "motion_queue.hpp"

#include <algorithm>
#include <cmath>

namespace burin::sim {

namespace {
Vec3 lerp(Vec3 a, Vec3 b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
}
Vec3 unit_direction(const Block& b) {
  const double dx = b.to.x - b.from.x, dy = b.to.y - b.from.y, dz = b.to.z - b.from.z;
  const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
  return l > 0 ? Vec3{dx / l, dy / l, dz / l} : Vec3{};
}
}  // namespace

bool MotionQueue::has_dwell() const {
  return std::any_of(q_.begin(), q_.end(),
                     [](const Block& b) { return b.kind == Block::Kind::dwell; });
}

double MotionQueue::length_mm(const Block& b) const {
  if (b.kind == Block::Kind::dwell) return 0;
  const double dx = b.to.x - b.from.x, dy = b.to.y - b.from.y, dz = b.to.z - b.from.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz) / s_.units_per_mm;
}

void MotionQueue::push(const Block& b) {
  if (q_.empty() && b.kind == Block::Kind::move) rest_ = b.from;
  q_.push_back(b);
}

// Trapezoid: accelerate from `entry`, cruise at most at the feed, leave at the junction speed
// to the next queued block (0 if none: the planner must be able to stop).
double MotionQueue::duration(const Block& b, double entry, double& exit) const {
  exit = 0;
  if (b.kind == Block::Kind::dwell) return b.seconds;
  const double length = length_mm(b);
  const double v_max = std::max(b.feed / 60.0, 1e-3);
  const double a = std::max(s_.acceleration, 1e-3);
  if (length <= 0) return 0;
  if (q_.size() > 1 && q_[1].kind == Block::Kind::move) {
    const Vec3 u1 = unit_direction(b), u2 = unit_direction(q_[1]);
    const double cos_theta = -(u1.x * u2.x + u1.y * u2.y + u1.z * u2.z);
    double v_junction = 0;
    if (cos_theta < -0.999999) {
      v_junction = v_max;
    } else if (cos_theta < 0.999999) {
      const double sin_half = std::sqrt(0.5 * (1.0 - cos_theta));
      v_junction = std::sqrt(a * s_.junction_deviation * sin_half / (1.0 - sin_half));
    }
    exit = std::min({v_junction, v_max, std::max(q_[1].feed / 60.0, 1e-3)});
  }
  entry = std::min(entry, v_max);
  exit = std::min(exit, std::sqrt(entry * entry + 2 * a * length));
  const double peak =
      std::min(v_max, std::sqrt((2 * a * length + entry * entry + exit * exit) / 2));
  const double d_acc = (peak * peak - entry * entry) / (2 * a);
  const double d_dec = (peak * peak - exit * exit) / (2 * a);
  const double cruise = std::max(0.0, length - d_acc - d_dec);
  return (peak - entry) / a + (peak - exit) / a + cruise / peak;
}

void MotionQueue::start_front() {
  double exit = 0;
  front_total_ = duration(q_.front(), exit_speed_, exit);
  exit_speed_ = exit;
  front_done_ = 0;
  started_ = true;
}

void MotionQueue::advance(double now, const std::function<void(const Block&)>& done) {
  if (hold_ || q_.empty() || clock_ < 0) {
    clock_ = now;  // nothing runs: the time passes unused
    return;
  }
  const bool instant = s_.speed <= 0;
  double budget = std::max(0.0, now - clock_) * s_.speed;
  clock_ = now;
  while (!q_.empty()) {
    if (!started_) start_front();
    const double left = front_total_ - front_done_;
    if (!instant && left > budget) {
      front_done_ += budget;
      return;
    }
    budget -= left;
    if (q_.front().kind == Block::Kind::move) rest_ = q_.front().to;
    done(q_.front());
    q_.pop_front();
    started_ = false;
  }
  exit_speed_ = 0;
  // Drained before `now`: a block queued next starts when the last one ended, not later.
  if (!instant) clock_ = now - budget / s_.speed;
}

void MotionQueue::clear(const std::function<void(const Block&)>& done) {
  if (!q_.empty() && started_ && q_.front().kind == Block::Kind::move) {
    Block cut = q_.front();
    cut.to = position();
    rest_ = cut.to;
    if (front_done_ > 0) done(cut);
  }
  q_.clear();
  started_ = false;
  exit_speed_ = 0;
}

Vec3 MotionQueue::position() const {
  if (q_.empty() || !started_ || q_.front().kind != Block::Kind::move) return rest_;
  const double t = front_total_ > 0 ? std::clamp(front_done_ / front_total_, 0.0, 1.0) : 1.0;
  return lerp(q_.front().from, q_.front().to, t);
}

double MotionQueue::feed_now() const {
  if (hold_ || q_.empty() || !started_ || q_.front().kind != Block::Kind::move) return 0;
  return q_.front().feed;
}

}  // namespace burin::sim
