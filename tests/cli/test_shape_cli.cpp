// `burin shape` sub-commands as a user runs them (subprocess): append, list, remove, and a bad
// op that must leave the scene file untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "burin/core/op_schema.hpp"
#include "cli_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace {

namespace test = burin::test;

namespace fs = std::filesystem;
using nlohmann::json;

using test::CliRun;
using test::read_file;

class ShapeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("burin-shape-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    scene_ = (dir_ / "scene.json").string();
    std::ofstream(scene_) << R"({"burin": 1, "canvas": {"width": 100, "height": 100},
      "shapes": [{"name": "a", "mask": [[[10, 10], [90, 10], [90, 90], [10, 90]]],
                  "width": 0.5, "spacing": 2, "direction": 0},
                 {"name": "b", "mask": [[[0, 0], [20, 0], [20, 20]]],
                  "width": 0.3, "spacing": 1, "direction": 90}]})";
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun burin(const std::string& args) { return test::run_burin(args); }
  json ops(const std::string& shape_index = "0") {
    const json doc = json::parse(read_file(scene_));
    const json& s = doc["shapes"][std::stoul(shape_index)];
    return s.contains("ops") ? s["ops"] : json::array();
  }

  fs::path dir_;
  std::string scene_;
};

TEST_F(ShapeCli, AppendListAndRemoveRoundTrip) {
  CliRun r = burin("shape fill " + scene_ +
                   " --field width --kind linear --values 0.2,1 "
                   "--start 10,0 --end 90,0 --alphas 1,0.5");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(ops().size(), 1u);
  EXPECT_EQ(ops()[0]["op"], "fill");
  EXPECT_EQ(ops()[0]["values"], json::parse("[0.2, 1]"));
  EXPECT_EQ(ops()[0]["start"], json::parse("[10, 0]"));

  ASSERT_EQ(burin("shape crosshatch " + scene_ + " --angle 45 --layers 2").code, 0);
  ASSERT_EQ(
      burin("shape multi-dir " + scene_ + " --guide '10,20 90,30' --guide '10,80 90,70'").code, 0);
  ASSERT_EQ(burin("shape density " + scene_ + " --shape b --factor 2").code, 0);
  EXPECT_EQ(ops("1").size(), 1u);
  ASSERT_EQ(ops().size(), 3u);
  EXPECT_EQ(ops()[2]["guides"].size(), 2u);

  r = burin("shape list " + scene_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("shape \"a\": 3 ops"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  0  fill  "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  1  crosshatch  {\"angle\":45,\"layers\":2}"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shape \"b\": 1 op\n  0  density"), std::string::npos) << r.out;

  r = burin("shape remove " + scene_ + " 1");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(ops().size(), 2u);
  EXPECT_EQ(ops()[0]["op"], "fill");
  EXPECT_EQ(ops()[1]["op"], "multi_dir");
}

TEST_F(ShapeCli, BadOpIsRefusedAndTheFileStaysAsItWas) {
  const std::string before = read_file(scene_);
  CliRun r = burin("shape blend " + scene_ +
                   " --field width --stroke '10,10 50,50' --radius -1 --width 1");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("/shapes/0/ops/0/radius"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(scene_), before);

  r = burin("shape fill " + scene_ + " --field width --kind simple --value abc");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("--value"), std::string::npos) << r.err;

  r = burin("shape remove " + scene_ + " 4 --shape b");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("no op 4 (the shape has 0 ops)"), std::string::npos) << r.err;
  r = burin("shape density " + scene_ + " --shape zz --factor 2");
  EXPECT_NE(r.err.find("no shape named \"zz\""), std::string::npos) << r.err;
  EXPECT_EQ(read_file(scene_), before);
  for (const auto& e : fs::directory_iterator(dir_))  // no temporary left behind
    EXPECT_TRUE(e.path().filename() == "scene.json" || e.path().extension() == ".txt") << e.path();
}

TEST_F(ShapeCli, BarrierOpTakesTheFieldsItSplitsAndRefusesAStoppingOneThatSplitsFewer) {
  CliRun r = burin("shape barrier " + scene_ + " --curve '50,10 50,90' --splits width,spacing");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(ops().size(), 1u);
  EXPECT_EQ(ops()[0]["op"], "barrier");
  EXPECT_EQ(ops()[0]["splits"], json::parse(R"(["width", "spacing"])"));
  const std::string before = read_file(scene_);
  r = burin("shape barrier " + scene_ + " --curve '50,10 50,90' --splits width --stops true");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("/shapes/0/ops/1/stops: a barrier that stops streamlines splits every "
                       "field"),
            std::string::npos)
      << r.err;
  r = burin("shape barrier " + scene_ + " --curve '50,10 50,90' --stops maybe");
  EXPECT_NE(r.err.find("--stops"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(scene_), before);
}

TEST_F(ShapeCli, CreateOpsStartANewSceneAndShape) {
  const std::string fresh = (dir_ / "new.json").string();
  CliRun r = burin("shape create_from_curve " + fresh +
                   " --name blob --curve '10,10 60,12 50,50 12,40' --spacing 1.5 --width 0.4 "
                   "--canvas 100,80");
  ASSERT_EQ(r.code, 0) << r.err;
  json doc = json::parse(read_file(fresh));
  EXPECT_EQ(doc["canvas"]["height"], 80);
  ASSERT_EQ(doc["shapes"].size(), 1u);
  EXPECT_EQ(doc["shapes"][0]["name"], "blob");
  EXPECT_EQ(doc["shapes"][0]["ops"][0]["op"], "create_from_curve");
  r = burin("shape create-from-strokes " + fresh +
            " --name hill --stroke '0,0 50,5' --stroke '0,30 50,40' --widths 0.1,0.9");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(read_file(fresh))["shapes"].size(), 2u);
  r = burin("shape create_from_curve " + fresh + " --name hill --curve '0,0 5,0 5,5'");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("exists already"), std::string::npos) << r.err;
  EXPECT_EQ(burin("shape fill --help").code, 0);
}

// The sub-commands come from the op registry: every registered op is one (with its alias), and
// every field with a flag is one of its options.
TEST_F(ShapeCli, EveryRegisteredOpIsASubCommandWithItsFieldsAsOptions) {
  for (const ops::OpSpec& spec : ops::op_registry()) {
    for (const std::string& name : {std::string(spec.name), std::string(spec.alias)}) {
      if (name.empty()) continue;
      const CliRun r = burin("shape " + name + " --help");
      ASSERT_EQ(r.code, 0) << name << ": " << r.err;
      EXPECT_NE(r.out.find(spec.description), std::string::npos) << name;
      for (const ops::FieldSpec& f : spec.fields) {
        const std::string flag = ops::field_flag(f);
        if (!flag.empty()) {
          EXPECT_NE(r.out.find(flag + " "), std::string::npos) << name << flag;
        }
      }
    }
  }
}

}  // namespace
