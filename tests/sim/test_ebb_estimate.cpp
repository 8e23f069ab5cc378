// EBB time estimates on real scenes: the planner's time against (a) the board model's executed
// time (ISR ticks, pen delays included) on every example scene, within 2 %, and (b) for the A3
// illustration, a constant-acceleration reference written here by numeric integration of the
// speed limit along each run (v(x) = min(v_max, sqrt(v0^2 + 2ax), sqrt(v1^2 + 2a(L-x))), junction
// speeds from the deviation rule), with the same limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "burin/core/hatch.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/gcode/ebb_plan.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/sim/ebb_device.hpp"

namespace {

using namespace burin;
using namespace burin::core;  // scenes, marks, fields and the engine
using namespace burin::gcode;
namespace ge = burin::gcode::ebb;

std::vector<ge::PlanPath> scene_paths(const std::string& file, const std::string& paper) {
  const Scene scene = load_scene(file);
  const std::vector<Mark> marks = hatch_scene(scene, HatchOptions{});
  const MachineProfile machine =
      load_machine_profile(BURIN_SOURCE_DIR "/configs/machines/grbl-z-axis.toml");
  const Plan plan =
      plan_marks(marks, machine, PlanOptions{}, unplaced(machine, machine.paper(paper)));
  return ge::ebb_paths(plan);
}

// Runs the job on the board model in instant mode; returns its executed seconds.
double board_seconds(const ge::EbbPlan& plan) {
  sim::EbbDevice dev(MachineProfile{}, sim::Faults{}, 0.0, {});
  std::string job = "CU,4,16\r";
  for (const ge::EbbMove& m : plan.moves) job += ge::move_command(m, ge::MoveSyntax::lm) + "\r";
  while (!job.empty()) {
    const size_t n = std::min<size_t>(job.size(), size_t(dev.rx_free()));
    dev.receive(job.substr(0, n), 0);
    job.erase(0, n);
    dev.advance(0);
  }
  dev.advance(0);
  EXPECT_EQ(dev.steps(0), plan.end_steps[0]);
  EXPECT_EQ(dev.steps(1), plan.end_steps[1]);
  return dev.busy_seconds();
}

TEST(EbbEstimate, PlannedTimeMatchesTheBoardOnEveryExampleScene) {
  std::vector<std::string> scenes;
  for (const auto& e : std::filesystem::directory_iterator(BURIN_SOURCE_DIR "/configs/scenes"))
    if (e.path().extension() == ".json") scenes.push_back(e.path().string());
  std::sort(scenes.begin(), scenes.end());
  ASSERT_FALSE(scenes.empty());
  const long long home[2] = {0, 0};
  for (const std::string& s : scenes) {
    const bool a3 = s.find("a3") != std::string::npos;
    const auto paths = scene_paths(s, a3 ? "A3" : "A4");
    const ge::EbbPlan plan = ge::plan_ebb_motion(paths, ge::EbbLimits{}, ge::MoveSyntax::lm, home);
    const double board = board_seconds(plan);
    std::printf("%-28s planned %8.1f s  board %8.1f s  (%+.3f %%)\n",
                std::filesystem::path(s).filename().c_str(), plan.seconds, board,
                100 * (plan.seconds - board) / board);
    EXPECT_NEAR(plan.seconds, board, 0.02 * board) << s;
  }
}

// ---- the reference planner ----------------------------------------------------------------

struct Lim {
  double v, a;
};

// Seconds along one run of points from rest to rest.
double reference_run(const std::vector<Vec2>& pts, Lim lim, double deviation, double spm) {
  std::vector<Vec2> p;
  for (const Vec2& q : pts)
    if (p.empty() || std::hypot(q.x - p.back().x, q.y - p.back().y) > 1e-9) p.push_back(q);
  if (p.size() < 2) return 0;
  const size_t n = p.size() - 1;
  std::vector<double> len(n), vmax(n), vj(n + 1, 0.0);
  std::vector<Vec2> u(n);
  for (size_t i = 0; i < n; ++i) {
    len[i] = std::hypot(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
    u[i] = {(p[i + 1].x - p[i].x) / len[i], (p[i + 1].y - p[i].y) / len[i]};
    // The machine's own limit: neither motor above 24,000 steps/s.
    const double k = std::max(std::fabs(u[i].x + u[i].y), std::fabs(u[i].x - u[i].y));
    vmax[i] = std::min(lim.v, 24000.0 / (spm * k));
  }
  for (size_t i = 1; i < n; ++i) {
    const double c = u[i - 1].x * u[i].x + u[i - 1].y * u[i].y;  // cos of the turn
    const double half = std::sqrt(std::max(0.0, (1 + c) / 2));   // sin of half the inner angle
    double v = half >= 0.999999 ? 0 : std::sqrt(lim.a * deviation * half / (1 - half));
    if (c > 0.999999) v = 1e9;
    vj[i] = std::min({v, vmax[i - 1], vmax[i]});
  }
  for (size_t i = n; i-- > 0;)
    vj[i] = std::min(vj[i], std::sqrt(vj[i + 1] * vj[i + 1] + 2 * lim.a * len[i]));
  for (size_t i = 0; i < n; ++i)
    vj[i + 1] = std::min(vj[i + 1], std::sqrt(vj[i] * vj[i] + 2 * lim.a * len[i]));
  double t = 0;
  for (size_t i = 0; i < n; ++i) {
    const int steps = std::max(200, int(len[i] / 0.002));
    const double dx = len[i] / steps;
    for (int k = 0; k < steps; ++k) {
      const double x = (k + 0.5) * dx;
      const double v = std::min({vmax[i], std::sqrt(vj[i] * vj[i] + 2 * lim.a * x),
                                 std::sqrt(vj[i + 1] * vj[i + 1] + 2 * lim.a * (len[i] - x))});
      t += dx / v;
    }
  }
  return t;
}

double reference_seconds(const std::vector<ge::PlanPath>& paths, const ge::EbbLimits& L) {
  double t = 0;
  Vec2 at{0, 0};
  bool down = false;
  for (const auto& path : paths) {
    if (path.points.empty()) continue;
    if (!(path.points.front() == at)) {
      if (down) t += L.pen_up_ms / 1000.0;
      down = false;
      t += reference_run({at, path.points.front()}, {L.pen_up.speed, L.pen_up.acceleration},
                         L.junction_deviation, L.steps_per_mm);
    }
    if (!down) t += L.pen_down_ms / 1000.0;
    down = true;
    t += reference_run(path.points, {L.pen_down.speed, L.pen_down.acceleration},
                       L.junction_deviation, L.steps_per_mm);
    at = path.points.back();
  }
  if (down) t += L.pen_up_ms / 1000.0;
  return t;
}

TEST(EbbEstimate, A3IllustrationBesideAConstantAccelerationReference) {
  const auto paths = scene_paths(BURIN_SOURCE_DIR "/configs/scenes/illustration-a3.json", "A3");
  const ge::EbbLimits lim;
  const long long home[2] = {0, 0};
  const ge::EbbPlan plan = ge::plan_ebb_motion(paths, lim, ge::MoveSyntax::lm, home);
  const double ref = reference_seconds(paths, lim);
  std::printf(
      "A3 illustration: %zu pen paths, %zu EBB commands; planned %.1f s, reference "
      "%.1f s (%+.2f %%)\n",
      paths.size(), plan.moves.size(), plan.seconds, ref, 100 * (plan.seconds - ref) / ref);
  EXPECT_NEAR(plan.seconds, ref, 0.01 * ref);
}

}  // namespace
