// 2-opt and Or-opt on a closed tour home -> items -> home. Each item is a pen path with two
// ends; a tour edge joins the exit of one item to the entry of the next. Reversing a stretch
// of the tour also reverses every item in it, which is allowed.
#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <deque>

#include "burin/gcode/order.hpp"

namespace burin::gcode {
namespace {

constexpr double kEps = 1e-9;  // mm, gains below this are noise

// CPU time of this thread: the safety cap should not fire because other processes are busy.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct EndCloud {  // nanoflann adaptor over both ends of every item
  const std::vector<Vec2>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const {
    return d == 0 ? (*points)[i].x : (*points)[i].y;
  }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using EndTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, EndCloud>,
                                                    EndCloud, 2, std::size_t>;

class Tour {
 public:
  Tour(const std::vector<OrderItem>& items, Vec2 home, const std::vector<OrderStep>& order)
      : n_(items.size() + 1) {
    ends_.reserve(2 * n_);
    entry_.assign(n_, 0);
    for (const OrderStep& s : order) entry_[s.item] = s.entry;
    // A closed item keeps the entry greedy gave it: both its ends are that point.
    for (std::size_t i = 0; i + 1 < n_; ++i) {
      const OrderItem& it = items[i];
      ends_.push_back(it.loop.empty() ? it.start : it.loop[entry_[i]]);
      ends_.push_back(it.loop.empty() ? it.end : it.loop[entry_[i]]);
    }
    ends_.push_back(home), ends_.push_back(home);  // item n-1: the depot
    tour_.push_back(n_ - 1);
    flip_.assign(n_, false);
    for (const OrderStep& s : order) tour_.push_back(s.item), flip_[s.item] = s.reversed;
    pos_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) pos_[tour_[i]] = i;
  }
  std::size_t size() const { return n_; }
  const std::vector<Vec2>& ends() const { return ends_; }

  // Direction-relative view: dir +1 walks the array forward, -1 backward.
  std::size_t next(std::size_t k, int dir) const {
    return tour_[(pos_[k] + (dir > 0 ? 1 : n_ - 1)) % n_];
  }
  // Entry / exit end of item k when walking in dir.
  Vec2 entry(std::size_t k, int dir) const { return ends_[2 * k + ((flip_[k] != 0) == (dir > 0))]; }
  Vec2 exit(std::size_t k, int dir) const { return ends_[2 * k + ((flip_[k] != 0) != (dir > 0))]; }
  // Which direction makes end `e` (0 start, 1 end) of item k its exit.
  int dir_with_exit(std::size_t k, int e) const { return (e == 1) == !flip_[k] ? 1 : -1; }
  // Steps from u to v walking in dir.
  std::size_t steps(std::size_t u, std::size_t v, int dir) const {
    return dir > 0 ? (pos_[v] + n_ - pos_[u]) % n_ : (pos_[u] + n_ - pos_[v]) % n_;
  }

  // Edges a->b and c->d (b follows a, d follows c, same walking direction) become a-c and b-d:
  // the stretch b..c is reversed (or, cheaper and equivalent, everything else).
  void two_opt(std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
    (void)d;
    if (next(a, 1) == b)
      reverse(pos_[b], pos_[c]);
    else
      reverse(pos_[c], pos_[b]);  // walking backward: in array order d, c, ..., b, a
  }
  // Items a two_opt(a, b, c, d) would move (the shorter side).
  std::size_t reversal_length(std::size_t a, std::size_t b, std::size_t c) const {
    const std::size_t len =
        next(a, 1) == b ? (pos_[c] + n_ - pos_[b]) % n_ + 1 : (pos_[b] + n_ - pos_[c]) % n_ + 1;
    return std::min(len, n_ - len);
  }
  std::size_t work() const { return work_; }

  std::vector<OrderStep> steps_from_home() const {
    std::vector<OrderStep> out;
    out.reserve(n_ - 1);
    const std::size_t home = pos_[n_ - 1];
    for (std::size_t i = 1; i < n_; ++i) {
      const std::size_t k = tour_[(home + i) % n_];
      out.push_back({k, flip_[k] != 0, entry_[k]});
    }
    return out;
  }

 private:
  // Reverses array positions i..j (cyclic, inclusive), flipping each item.
  void reverse(std::size_t i, std::size_t j) {
    std::size_t len = (j + n_ - i) % n_ + 1;
    if (2 * len > n_ && len < n_) {  // the complement is shorter
      const std::size_t ni = (j + 1) % n_, nj = (i + n_ - 1) % n_;
      i = ni, j = nj, len = n_ - len;
    }
    work_ += len;
    for (std::size_t s = 0; s < len / 2; ++s) {
      const std::size_t pi = (i + s) % n_, pj = (j + n_ - s) % n_;
      std::swap(tour_[pi], tour_[pj]);
      pos_[tour_[pi]] = pi, pos_[tour_[pj]] = pj;
      flip_[tour_[pi]] ^= 1, flip_[tour_[pj]] ^= 1;
    }
    if (len % 2) flip_[tour_[(i + len / 2) % n_]] ^= 1;
  }

  std::size_t n_;
  std::vector<Vec2> ends_;
  std::vector<std::size_t> tour_, pos_;
  std::vector<char> flip_;
  std::vector<std::size_t> entry_;  // closed items: index of the entry point, fixed here
  std::size_t work_ = 0;            // items moved by reversals, for the work budget
};

class Improver {
 public:
  Improver(Tour& tour, const ImproveOptions& options, ImproveReport& report)
      : t_(tour), options_(options), report_(report), in_queue_(tour.size(), true) {
    build_neighbours();
    start_ = thread_cpu_seconds();
    budget_ = options.evaluations_per_item * tour.size();
    // Long reversals dominate on big tours; skip moves that would move more than this.
    max_reversal_ = options.max_reversal   ? options.max_reversal
                    : tour.size() <= 20000 ? tour.size()
                                           : std::size_t(30 * std::sqrt(double(tour.size())));
  }

  void run() {
    std::deque<std::size_t> queue;
    for (std::size_t k = 0; k < t_.size(); ++k) queue.push_back(k);
    while (!queue.empty() && !out_of_budget()) {
      report_.work = report_.evaluations + t_.work();
      const std::size_t a = queue.front();
      queue.pop_front();
      in_queue_[a] = false;
      touched_.clear();
      if (improve_at(a)) {
        touched_.push_back(a);
        for (std::size_t k : touched_)
          if (!in_queue_[k]) in_queue_[k] = true, queue.push_back(k);
      }
    }
  }

 private:
  void build_neighbours() {
    const std::vector<Vec2>& ends = t_.ends();
    EndCloud cloud{&ends};
    EndTree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    const std::size_t want = std::size_t(options_.neighbours) + 2;
    neighbours_.assign(ends.size() * std::size_t(options_.neighbours), SIZE_MAX);
    std::vector<std::size_t> idx(want);
    std::vector<double> d2(want);
    for (std::size_t e = 0; e < ends.size(); ++e) {
      const double q[2] = {ends[e].x, ends[e].y};
      const std::size_t found = tree.knnSearch(q, want, idx.data(), d2.data());
      std::size_t filled = 0;
      for (std::size_t i = 0; i < found && filled < std::size_t(options_.neighbours); ++i)
        if (idx[i] / 2 != e / 2)
          neighbours_[e * std::size_t(options_.neighbours) + filled++] = idx[i];
    }
  }

  bool out_of_budget() {
    if (report_.evaluations + t_.work() >= budget_) return report_.budget_exhausted = true;
    if ((report_.evaluations & 1023) == 0 && thread_cpu_seconds() - start_ > options_.max_seconds)
      return report_.time_capped = true;
    return false;
  }

  // Tries moves that give end `e` of item a a new neighbour; applies the first gain found.
  bool improve_at(std::size_t a) {
    for (int e = 0; e < 2; ++e) {
      const int dir = t_.dir_with_exit(a, e);  // walk so that end e is a's exit
      const std::size_t b = t_.next(a, dir);
      const Vec2 t1 = t_.exit(a, dir), t2 = t_.entry(b, dir);
      const double d12 = distance(t1, t2);
      const std::size_t k = std::size_t(options_.neighbours);
      for (std::size_t i = 0; i < k; ++i) {
        const std::size_t end_id = neighbours_[(2 * a + std::size_t(e)) * k + i];
        if (end_id == SIZE_MAX) break;
        const std::size_t c = end_id / 2;
        const Vec2 t3 = t_.ends()[end_id];
        const double d13 = distance(t1, t3);
        if (d13 + kEps >= d12) break;  // neighbours are sorted: no gain beyond here
        ++report_.evaluations;
        const bool t3_is_exit = t_.dir_with_exit(c, int(end_id % 2)) == dir;
        if (t3_is_exit ? try_two_opt(a, b, c, dir, d12, d13) : false) return true;
        if (try_or_opt(a, b, c, t3_is_exit, dir, d12, d13)) return true;
        if (try_insertion(a, b, c, t3_is_exit, dir, d12, d13)) return true;
      }
    }
    return false;
  }

  // a->b ... c->d  ==>  a-c (exit to exit), b-d (entry to entry).
  bool try_two_opt(std::size_t a, std::size_t b, std::size_t c, int dir, double d12, double d13) {
    if (c == a || c == b) return false;
    const std::size_t d = t_.next(c, dir);
    const double gain = d12 + distance(t_.exit(c, dir), t_.entry(d, dir)) - d13 -
                        distance(t_.entry(b, dir), t_.entry(d, dir));
    if (gain <= kEps || t_.reversal_length(a, b, c) > max_reversal_) return false;
    t_.two_opt(a, b, c, d);
    ++report_.two_opt_moves;
    touched_.insert(touched_.end(), {b, c, d});
    return true;
  }

  // Moves a stretch S of 1..3 items that ends (or starts) at c in between a and b, with c
  // next to a: a -> c ... -> b.
  bool try_or_opt(std::size_t a, std::size_t b, std::size_t c, bool c_exit_next_to_a, int dir,
                  double d12, double d13) {
    // Walk S away from c: if c's exit meets a, S is reversed into place (S runs backward).
    const int sdir = c_exit_next_to_a ? -dir : dir;
    std::size_t far = c;
    for (int len = 1; len <= 3; ++len) {
      if (far == a || far == b) return false;
      // In sdir, S = c .. far; p = before c, q = after far.
      const std::size_t p = t_.next(c, -sdir), q = t_.next(far, sdir);
      if (p == a || p == b || q == a || q == b) {
        // Adjacent to the target edge: handled by 2-opt, or no change.
      } else {
        const double removed = distance(t_.exit(p, sdir), t_.entry(c, sdir)) +
                               distance(t_.exit(far, sdir), t_.entry(q, sdir)) -
                               distance(t_.exit(p, sdir), t_.entry(q, sdir));
        const double inserted = d13 + distance(t_.exit(far, sdir), t_.entry(b, dir)) - d12;
        // The moves reverse about the stretch between S and the target edge.
        const std::size_t apart = std::min(t_.steps(b, c, dir), t_.steps(c, a, dir));
        if (removed - inserted > kEps && apart <= max_reversal_) {
          insert_stretch(a, b, c, far, sdir == dir, dir);
          ++report_.or_opt_moves;
          touched_.insert(touched_.end(), {p, q, c, far, b});
          return true;
        }
      }
      far = t_.next(far, sdir);
      if (far == c) return false;
    }
    return false;
  }

  // Or-opt with a stretch of any length (up to max_reversal): S runs from c to an item g whose
  // far end is one of the nearest ends of b's entry, so both new edges are short. This moves
  // whole runs of hatching that greedy left behind, which 1..3-item Or-opt cannot.
  bool try_insertion(std::size_t a, std::size_t b, std::size_t c, bool c_exit_next_to_a, int dir,
                     double d12, double d13) {
    const int sdir = c_exit_next_to_a ? -dir : dir;
    const Vec2 t2 = t_.entry(b, dir);
    const std::size_t p = t_.next(c, -sdir);
    if (p == a || p == b || c == a || c == b) return false;
    const std::size_t to_a = t_.steps(c, a, sdir), to_b = t_.steps(c, b, sdir);
    const std::size_t k = std::size_t(options_.neighbours);
    const std::size_t b_entry = 2 * b + (t_.entry(b, dir) == t_.ends()[2 * b] ? 0 : 1);
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t end_id = neighbours_[b_entry * k + i];
      if (end_id == SIZE_MAX) break;
      const std::size_t g = end_id / 2;
      const double dgb = distance(t_.ends()[end_id], t2);
      if (d13 + dgb + kEps >= d12 + removable_bound(c, p, sdir)) break;
      if (t_.dir_with_exit(g, int(end_id % 2)) != sdir) continue;  // that end must be S's exit
      const std::size_t len = t_.steps(c, g, sdir);
      if (len < 3 || len >= to_a || len >= to_b) continue;  // short stretches: try_or_opt
      const std::size_t q = t_.next(g, sdir);
      if (q == a || q == b) continue;
      ++report_.evaluations;
      const double removed = distance(t_.exit(p, sdir), t_.entry(c, sdir)) +
                             distance(t_.exit(g, sdir), t_.entry(q, sdir)) -
                             distance(t_.exit(p, sdir), t_.entry(q, sdir));
      const double inserted = d13 + dgb - d12;
      const std::size_t apart = std::min(t_.steps(b, c, dir), t_.steps(c, a, dir));
      if (removed - inserted > kEps && apart + len <= max_reversal_) {
        insert_stretch(a, b, c, g, sdir == dir, dir);
        ++report_.or_opt_moves;
        touched_.insert(touched_.end(), {p, q, c, g, b});
        return true;
      }
    }
    return false;
  }
  // Cut-off for the sorted candidates: once the two new edges cost more than the edge a -> b
  // plus the edge p -> c that cutting S out frees, a gain is unlikely (a heuristic, not a
  // bound: the edge at S's far end also goes).
  double removable_bound(std::size_t c, std::size_t p, int sdir) const {
    return distance(t_.exit(p, sdir), t_.entry(c, sdir));
  }

  // Puts stretch s1..sL (walking `dir` when forward, else walking -dir from s1) between x and y
  // so that x -> s1 ... sL -> y, using two or three 2-opt moves.
  void insert_stretch(std::size_t x, std::size_t y, std::size_t s1, std::size_t sl, bool forward,
                      int dir) {
    // Bring to the form "x -> y ... p -> first ... last -> q" walking w.
    std::size_t first = forward ? s1 : sl, last = forward ? sl : s1;
    int w = dir;
    if (t_.steps(y, first, w) > t_.steps(y, x, w)) {  // S lies before x: mirror the picture
      w = -w;
      std::swap(x, y);
      std::swap(first, last);
    }
    const std::size_t p = t_.next(first, -w), q = t_.next(last, w);
    // x y .. p F..L q  ->  x p .. y F..L q  ->  x L..F y .. p q
    t_.two_opt(x, y, p, first);
    t_.two_opt(x, p, last, q);
    // Now x -> last ... first -> y with S reversed once: right for a reversed insertion; a
    // forward one needs S turned back.
    if (forward) t_.two_opt(x, last, first, y);
  }

  Tour& t_;
  const ImproveOptions& options_;
  ImproveReport& report_;
  std::vector<bool> in_queue_;
  std::vector<std::size_t> neighbours_, touched_;
  double start_ = 0;  // s of this thread's CPU time
  std::size_t budget_ = 0, max_reversal_ = 0;
};

}  // namespace

void rotate_loops(const std::vector<OrderItem>& items, Vec2 home, std::vector<OrderStep>& order) {
  for (std::size_t i = 0; i < order.size(); ++i) {
    const OrderItem& it = items[order[i].item];
    if (it.loop.empty()) continue;
    const Vec2 before = i ? exit_point(items[order[i - 1].item], order[i - 1]) : home;
    const Vec2 after =
        i + 1 < order.size() ? entry_point(items[order[i + 1].item], order[i + 1]) : home;
    std::size_t best = order[i].entry;
    double best_mm = distance(before, it.loop[best]) + distance(it.loop[best], after);
    for (std::size_t k = 0; k < it.loop.size(); ++k) {
      const double mm = distance(before, it.loop[k]) + distance(it.loop[k], after);
      if (mm < best_mm - kEps) best = k, best_mm = mm;
    }
    order[i].entry = best;
  }
}

std::vector<OrderStep> improve_order(const std::vector<OrderItem>& items, Vec2 home,
                                     std::vector<OrderStep> order, const ImproveOptions& options,
                                     ImproveReport* report) {
  ImproveReport local;
  ImproveReport& r = report ? *report : local;
  if (items.size() < 4 || order.size() != items.size()) return order;
  Tour tour(items, home, order);
  Improver(tour, options, r).run();
  return tour.steps_from_home();
}

}  // namespace burin::gcode
