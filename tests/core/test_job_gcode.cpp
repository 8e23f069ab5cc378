// The job's G-code section (burin/core/job.hpp, docs/firmware.md "G-code co-processor"): what
// the writer puts in, the shared reader gives back, and a section out of range is refused.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "aligned_job.hpp"
#include "burin/core/job.hpp"
#include "burin/core/job_writer.hpp"
#include "burin/core/scene_io.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

Scene default_scene() {
  return load_scene(std::string(BURIN_SOURCE_DIR) + "/configs/scenes/default.json");
}

// A damaged field with a correct CRC, so the section checks (not the CRC) must refuse it.
JobGcode sample(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-500, 500);
  JobGcode g;
  g.nib_width = 0.05 + std::abs(u(rng)) / 100;
  g.draw_feed = 100 + std::abs(u(rng)) * 10;
  g.travel_feed = 100 + std::abs(u(rng)) * 20;
  for (double& v : g.place) v = u(rng);
  g.width_scale = 0.1 + std::abs(u(rng)) / 100;
  for (double& v : g.machine) v = u(rng);
  g.passes_option = int(rng() % 1000);
  g.decimals = static_cast<std::uint32_t>(rng() % 7);
  g.rapid_travel = static_cast<std::uint32_t>(rng() % 2);
  g.mark_points = static_cast<std::uint32_t>(1 + rng() % kJobMaxMarkPoints);
  return g;
}

TEST(JobGcode, RandomSectionsRoundTripAndLeaveTheShapesAlone) {
  const Scene scene = default_scene();
  Aligned plain(pack_job(scene, {}));
  JobHeader hp;
  ASSERT_EQ(check_job(plain.data(), plain.size, hp), JobStatus::ok);
  std::mt19937 rng(1414);
  for (int trial = 0; trial < 50; ++trial) {
    JobGcode g = sample(rng);
    std::string texts[4];
    for (std::string& t : texts) {
      const std::size_t n = rng() % 200;  // 0 .. 199 characters: padding of every length
      for (std::size_t i = 0; i < n; ++i)
        t += i % 17 == 16 ? '\n' : static_cast<char>(' ' + rng() % 95);
    }
    g.start = texts[0].c_str(), g.pen_down = texts[1].c_str();
    g.pen_up = texts[2].c_str(), g.end = texts[3].c_str();
    Aligned job(pack_job(scene, {}, &g));
    JobHeader h;
    ASSERT_EQ(check_job(job.data(), job.size, h), JobStatus::ok) << trial;
    EXPECT_EQ(h.records_end, hp.records_end);  // the records are those of the plain job
    EXPECT_EQ(std::memcmp(job.data() + 32, plain.data() + 32, hp.records_end - 32), 0);
    JobGcode r;
    ASSERT_TRUE(read_job_gcode(job.data(), h, r));
    EXPECT_EQ(r.nib_width, g.nib_width);
    EXPECT_EQ(r.draw_feed, g.draw_feed);
    EXPECT_EQ(r.travel_feed, g.travel_feed);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(r.place[i], g.place[i]);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(r.machine[i], g.machine[i]);
    EXPECT_EQ(r.width_scale, g.width_scale);
    EXPECT_EQ(r.passes_option, g.passes_option);
    EXPECT_EQ(r.decimals, g.decimals);
    EXPECT_EQ(r.rapid_travel, g.rapid_travel);
    EXPECT_EQ(r.mark_points, g.mark_points);
    EXPECT_EQ(std::string(r.start), texts[0]);
    EXPECT_EQ(std::string(r.pen_down), texts[1]);
    EXPECT_EQ(std::string(r.pen_up), texts[2]);
    EXPECT_EQ(std::string(r.end), texts[3]);
    JobShapes shapes(job.data(), h);
    ShapeView v;
    std::size_t count = 0;
    while (shapes.next(v)) ++count;
    EXPECT_EQ(count, scene.shapes.size());
  }
}

TEST(JobGcode, APlainJobHasNoSection) {
  Aligned job(pack_job(default_scene(), {}));
  JobHeader h;
  ASSERT_EQ(check_job(job.data(), job.size, h), JobStatus::ok);
  JobGcode g;
  EXPECT_FALSE(read_job_gcode(job.data(), h, g));
}

TEST(JobGcode, FieldsOutOfRangeAreRefused) {
  const Scene scene = default_scene();
  JobGcode g;
  g.nib_width = 0.3, g.draw_feed = 3000, g.travel_feed = 6000, g.mark_points = 64;
  g.start = "G21\nG90", g.pen_down = "M3 S1000", g.pen_up = "M5", g.end = "G0 X0 Y0";
  const std::vector<std::uint8_t> clean = pack_job(scene, {}, &g);
  JobHeader h;
  ASSERT_EQ(check_job(Aligned(clean).data(), clean.size(), h), JobStatus::ok);
  const std::size_t at = h.records_end;
  struct Fault {
    const char* what;
    std::size_t offset;  // from the section's start
    double f64;          // written when size == 8
    std::uint32_t u32;   // written when size == 4
    int size;
  };
  const double nan = std::nan("");
  const Fault faults[] = {
      {"magic", 0, 0, 0x12345678u, 4},
      {"section version", 4, 0, 2, 4},
      {"section bytes", 8, 0, 8, 4},
      {"nib 0", 16, 0.0, 0, 8},
      {"nib NaN", 16, nan, 0, 8},
      {"feed < 0", 24, -1.0, 0, 8},
      {"placement inf", 40, 1e300 * 10, 0, 8},
      {"width scale 0", 88, 0.0, 0, 8},
      {"machine huge", 96, 1e7, 0, 8},
      {"passes 1000", 144, 0, 1000, 4},
      {"decimals 7", 148, 0, 7, 4},
      {"rapid 2", 152, 0, 2, 4},
      {"mark points 0", 156, 0, 0, 4},
      {"mark points over limit", 156, 0, kJobMaxMarkPoints + 1, 4},
      {"text without NUL", 160, 0, 8 * 40, 4},
      {"text empty", 164, 0, 0, 4},
  };
  for (const Fault& f : faults) {
    std::vector<std::uint8_t> bad = clean;
    if (f.size == 8)
      std::memcpy(bad.data() + at + f.offset, &f.f64, 8);
    else
      std::memcpy(bad.data() + at + f.offset, &f.u32, 4);
    recrc(bad);
    Aligned job(bad);
    EXPECT_NE(check_job(job.data(), job.size, h), JobStatus::ok) << f.what;
  }
  // A control character inside a text.
  std::vector<std::uint8_t> bad = clean;
  bad[at + kJobGcodeHeaderBytes + 1] = 7;
  recrc(bad);
  EXPECT_EQ(check_job(Aligned(bad).data(), bad.size(), h), JobStatus::bad_record);
  // A section bit this reader does not know.
  bad = clean;
  bad[21] |= 4;
  recrc(bad);
  EXPECT_EQ(check_job(Aligned(bad).data(), bad.size(), h), JobStatus::bad_version);
  // The section bit without a section.
  bad = pack_job(scene, {});
  bad[21] = kJobSectionGcode;
  recrc(bad);
  EXPECT_EQ(check_job(Aligned(bad).data(), bad.size(), h), JobStatus::bad_record);
}

}  // namespace
}  // namespace burin
