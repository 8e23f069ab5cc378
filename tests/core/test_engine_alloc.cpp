// Proof that the engine allocates nothing while it runs: every global operator new and (outside
// sanitizer builds) every malloc-family call is counted while a flag is up, across a full
// generation of a scene with barriers, a nested mask and varying fields, in every seeding mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

#include "burin/core/shape_view_host.hpp"
#include "shape_builder.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void note() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  note();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  note();
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  note();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  note();
  *out = __libc_memalign(a, n);
  return *out != nullptr ? 0 : 12;  // ENOMEM
}
}
#endif

// The replacements pair malloc with free on purpose; GCC cannot see that through them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  note();
  if (void* p = std::malloc(n != 0 ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  note();
  return std::malloc(n != 0 ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return operator new(n, std::nothrow);
}
void* operator new(std::size_t n, std::align_val_t a) {
  note();
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return operator new(n, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

namespace burin::test {
namespace {

HatchingShape scene_with_barriers() {
  HatchingShape s = square_shape(80, 40, 1.5, 0.3, 20);
  s.mask.push_back(circle({40, 40}, 8));  // a hole: nested curves, even-odd
  s.barriers = {
      {{5, 30}, {40, 25}, {75, 35}}, {{20, 50}, {20, 75}}, {{50, 60}, {52, 62}, {70, 78}}};
  set_directions(s, [](Vec2 c) { return c.y < 30 ? tensor_deg(0) : tensor_deg(70 + c.x * 0.3); });
  set_spacing(s, [](Vec2 c) { return 1.2 + c.y / 80; });
  set_width(s, [](Vec2 c) { return 0.2 + c.x / 200; });
  return s;
}

TEST(EngineAlloc, CountingCatchesAnAllocation) {
  g_allocations = 0;
  g_counting = true;
  auto* volatile p = new int(3);
  void* volatile q = std::malloc(16);
  g_counting = false;
  delete p;
  std::free(q);
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  EXPECT_GE(g_allocations.load(), 2);
#else
  EXPECT_GE(g_allocations.load(), 1);
#endif
}

// The same with barrier roles: one splitting only the width (marks cross it, widths jump),
// one tapering the marks that end on it, one ordinary.
HatchingShape scene_with_barrier_roles() {
  HatchingShape s = scene_with_barriers();
  s.barrier_roles.resize(3);
  s.barrier_roles[0].flags = kSplitsWidth;
  s.barrier_roles[1].taper = 2;
  return s;
}

// The same with roles, choppiness rising across the shape and a feathered opacity (paper 8.3:
// the emitter cuts marks into dashes).
HatchingShape scene_with_messy_marks() {
  HatchingShape s = scene_with_barrier_roles();
  s.choppiness = ScalarGrid(s.cols, s.rows, 0.0);
  s.opacity = ScalarGrid(s.cols, s.rows, 1.0);
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols; ++c) {
      s.choppiness.at(c, r) = 0.8 * c / s.cols;
      s.opacity.at(c, r) = std::min(1.0, 2.0 * r / s.rows);
    }
  return s;
}

// A vortex and a source (with the saddle between them): critical points found, seeded around,
// loops closed on their seeds (docs/engine.md, "Critical points and loops").
HatchingShape scene_with_critical_points() {
  HatchingShape s = square_shape(100, 50, 2.0, 0.4, 0);
  set_directions(s, [](Vec2 p) {
    const Vec2 a = p - Vec2{30, 50}, b = p - Vec2{70, 50};
    return tensor_vec(Vec2{-a.y, a.x} * (1 / dot(a, a)) + b * (1 / dot(b, b)));
  });
  return s;
}

enum class AllocCase { paper, roles, messy, critical };
class EngineAllocScenes : public ::testing::TestWithParam<AllocCase> {};

TEST_P(EngineAllocScenes, FullGenerationWithBarriersAllocatesNothing) {
  const HatchingShape shape = GetParam() == AllocCase::paper      ? scene_with_barriers()
                              : GetParam() == AllocCase::roles    ? scene_with_barrier_roles()
                              : GetParam() == AllocCase::critical ? scene_with_critical_points()
                                                                  : scene_with_messy_marks();
  // The engine proper runs on a view (as on the MCU); building the view over a HatchingShape
  // flattens its curves, which allocates, and happens before the engine starts.
  const HostShapeView view(shape);
  const ShapeView& s = view.view();
  for (Seeding seeding : {Seeding::neighbour, Seeding::grid, Seeding::line}) {
    EngineOptions o;
    o.seeding = seeding;
    const std::size_t bytes = engine_bytes_needed(s, o);
    ASSERT_GT(bytes, 0u);
    std::unique_ptr<std::byte[]> arena(new std::byte[bytes]);
    MarkTally t;
    const MarkSink sink{&tally_mark, &t};
    g_allocations = 0;
    g_counting = true;
    const EngineRun run = run_engine(s, o, arena.get(), bytes, sink);
    g_counting = false;
    EXPECT_EQ(run.status, EngineStatus::ok) << describe(run.status);
    EXPECT_EQ(g_allocations.load(), 0) << "seeding " << int(seeding);
    EXPECT_GT(t.marks, 50u);
    EXPECT_EQ(t.points, run.points);
    EXPECT_LE(run.arena_used, bytes);
    if (GetParam() == AllocCase::critical) {
      EXPECT_EQ(run.critical_points, 3u);
    }
  }
}
INSTANTIATE_TEST_SUITE_P(EngineAlloc, EngineAllocScenes,
                         ::testing::Values(AllocCase::paper, AllocCase::roles, AllocCase::messy,
                                           AllocCase::critical),
                         [](const ::testing::TestParamInfo<AllocCase>& param_info) {
                           return param_info.param == AllocCase::paper      ? "paper"
                                  : param_info.param == AllocCase::roles    ? "roles"
                                  : param_info.param == AllocCase::critical ? "critical"
                                                                            : "messy";
                         });

}  // namespace
}  // namespace burin::test
