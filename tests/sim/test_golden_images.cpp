// Golden images: the planned pen paths drawn directly must match what the machine draws when
// the same plan goes through the writer, the simulator's interpreter and the raster (pixel IoU
// at 10 px/mm), for GRBL with a servo, GRBL with a Z axis, and HPGL on the HP 7475A.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "burin/gcode/dialect_writer.hpp"
#include "burin/gcode/plan.hpp"
#include "burin/gcode/writers.hpp"
#include "burin/machine/machine_map.hpp"
#include "burin/sim/interpret.hpp"
#include "burin/sim/raster.hpp"

namespace burin::sim {

using namespace burin::core;   // scenes, marks, fields and the engine
using namespace burin::gcode;  // the planner and the writers
namespace {

constexpr double kMinIou = 0.98;

MachineProfile machine(const std::string& name) {
  return load_machine_profile(std::string(BURIN_SOURCE_DIR) + "/configs/machines/" + name +
                              ".toml");
}

// Hatching-like strokes: parallel lines, a spiral, a zigzag and dots, two pens.
Plan sample_plan() {
  Plan plan;
  int mark = 0;
  for (int i = 0; i < 25; ++i) {
    const double y = 30 + i * 2.0;
    plan.paths.push_back(PenPath{1, mark++, {{20, y}, {20 + 60 + (i % 5) * 10.0, y + 5}}, {}});
  }
  PenPath spiral{1, mark++, {}, {}};
  for (int k = 0; k <= 600; ++k) {
    const double a = k * 0.05, r = 2 + a * 1.5;
    spiral.points.push_back({140 + r * std::cos(a), 90 + r * std::sin(a)});
  }
  plan.paths.push_back(spiral);
  PenPath zigzag{1, mark++, {}, {}};
  for (int k = 0; k < 40; ++k) zigzag.points.push_back({20.0 + k * 4, 200.0 + (k % 2) * 15});
  plan.paths.push_back(zigzag);
  for (int k = 0; k < 10; ++k) plan.paths.push_back(PenPath{2, mark++, {{30.0 + k * 15, 250}}, {}});
  for (int k = 0; k < 10; ++k)
    plan.paths.push_back(PenPath{2, mark++, {{30.0 + k * 15, 260}, {35.0 + k * 15, 275}}, {}});
  return plan;
}

std::string program_text(const std::vector<OutputLine>& lines) {
  std::string text;
  for (const OutputLine& l : lines) text += l.text + "\n";
  return text;
}

Raster through_machine(const Plan& plan, const MachineProfile& m) {
  const auto lines = write_job(plan, m);
  const Interpretation run = interpret_program(program_text(lines), m);
  EXPECT_EQ(run.error_line, 0) << run.error_text;
  Raster raster(m, "", RasterOptions{10, false});
  raster.add_moves(run.moves);
  return raster;
}

// The plan as the device can hold it: every point on the machine's grid (HPGL: whole plotter
// units of 0.025 mm; G-code: the writer's decimals).
Plan snapped_to_device(Plan plan, const MachineProfile& m) {
  const PaperProfile& paper = m.paper(m.default_paper);
  const double grid = m.dialect == Dialect::hpgl ? 1.0 : std::pow(10.0, -m.decimals);
  for (PenPath& p : plan.paths)
    for (Vec2& v : p.points) {
      Vec2 q = to_machine(v, m, paper);
      q = {std::round(q.x / grid) * grid, std::round(q.y / grid) * grid};
      v = to_scene(q, m, paper);
    }
  return plan;
}

class GoldenImage : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenImage, MachineDrawsWhatWasPlanned) {
  const MachineProfile m = machine(GetParam());
  const Plan plan = sample_plan();
  const Raster direct = render_plan(plan, m, "", RasterOptions{10, false});
  const Raster drawn = through_machine(plan, m);
  ASSERT_EQ(direct.width_px(), 2100);
  ASSERT_EQ(direct.height_px(), 2970);
  const double iou = ink_iou(direct, drawn);
  const double iou_grid = ink_iou(render_plan(snapped_to_device(plan, m), m, ""), drawn);
  std::printf("[ golden   ] %s: IoU %.4f vs plan, %.4f vs plan on the device grid (10 px/mm)\n",
              GetParam(), iou, iou_grid);
  EXPECT_GE(iou_grid, kMinIou) << "interpreter or raster lose or misplace ink";
  EXPECT_GE(iou, kMinIou);
}

INSTANTIATE_TEST_SUITE_P(Machines, GoldenImage,
                         ::testing::Values("generic-grbl-servo", "grbl-z-axis", "hp7475a"));

TEST(GoldenImage, TheMetricNoticesAHalfMillimetreShift) {
  const MachineProfile m = machine("generic-grbl-servo");
  const Plan plan = sample_plan();
  Plan shifted = plan;
  for (PenPath& p : shifted.paths)
    for (Vec2& v : p.points) v.x += 0.5;
  const double iou = ink_iou(render_plan(plan, m, ""), render_plan(shifted, m, ""));
  EXPECT_LT(iou, kMinIou) << "the threshold must be able to fail";
  EXPECT_DOUBLE_EQ(ink_iou(render_plan(plan, m, ""), render_plan(plan, m, "")), 1.0);
}

TEST(Raster, NibWidthAndColourComeFromThePen) {
  MachineProfile m = machine("generic-grbl-servo");
  Raster thin(m, "", {});
  thin.draw(1, {50, 50.05}, {150, 50.05});  // centred on a pixel row
  Raster wide(m, "", {});
  wide.draw(2, {50, 50.05}, {150, 50.05});
  auto ink = [](const Raster& r) {
    std::size_t n = 0;
    for (auto v : r.ink_mask()) n += v;
    return static_cast<double>(n);
  };
  // 100 mm long strokes: ink area ~ length x nib width x (10 px/mm)^2.
  EXPECT_NEAR(ink(thin), 100 * m.pen(1).nib_width * 100, 0.15 * 100 * m.pen(1).nib_width * 100);
  EXPECT_NEAR(ink(wide) / ink(thin), m.pen(2).nib_width / m.pen(1).nib_width, 0.25);
}

TEST(Raster, SavesPngSvgAndPdfAtomically) {
  const MachineProfile m = machine("generic-grbl-servo");
  Raster r = render_plan(sample_plan(), m, "", RasterOptions{2, true});
  const std::string dir = ::testing::TempDir();
  const std::pair<const char*, std::string> formats[] = {
      {"g.png", "\x89PNG"}, {"g.svg", "<?xml"}, {"g.pdf", "%PDF"}};
  for (const auto& [name, magic] : formats) {
    const std::string path = dir + name;
    r.save(path);
    std::ifstream in(path, std::ios::binary);
    std::string head(magic.size(), '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    EXPECT_EQ(head, magic) << name;
  }
  EXPECT_THROW(r.save(dir + "g.bmp"), std::runtime_error);
  std::ifstream none(dir + "g.bmp");
  EXPECT_FALSE(none.good()) << "a failed save leaves no file";
}

}  // namespace
}  // namespace burin::sim
