// What burin gcode / hpgl write goes through the simulator's interpreters (burin preview) without
// a single refused line, for every shipped profile and the pressure mode.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace burin::output_cli_sim_test {
namespace {

test::CliRun burin(const std::string& args) {
  return test::run_burin(args, "cd '" BURIN_SOURCE_DIR "' && ");
}

TEST(OutputCliSim, EveryProfileOutputRunsThroughTheSimulatorsInterpreter) {
  struct Case {
    const char* command;
    const char* machine;
    const char* extra;
    const char* paper;
  };
  const Case cases[] = {
      {"gcode", "generic-grbl-servo", "", "A4"},    {"gcode", "grbl-z-axis", "", "A4"},
      {"gcode", "grbl-z-axis", "--pressure", "A4"}, {"hpgl", "hp7475a", "", "A4"},
      {"hpgl", "roland-dxy1300", "", "A4"},
  };
  const auto dir = std::filesystem::temp_directory_path();
  for (const Case& c : cases) {
    const std::string job =
        (dir / ("burin-sim-job-" + std::to_string(::getpid()) + "." + c.command)).string();
    const std::string png =
        (dir / ("burin-sim-job-" + std::to_string(::getpid()) + ".png")).string();
    test::CliRun r = burin(std::string(c.command) + " configs/scenes/default.json -q -o " + job +
                           " --machine " + c.machine + " --paper " + c.paper + " " + c.extra);
    ASSERT_EQ(r.code, 0) << c.machine << ": " << r.err;
    r = burin("preview " + job + " -o " + png + " --machine " + c.machine + " --paper " + c.paper);
    EXPECT_EQ(r.code, 0) << c.machine << " " << c.extra << ": " << r.err;
    EXPECT_NE(r.err.find("moves drawn"), std::string::npos) << r.err;
    EXPECT_TRUE(std::filesystem::exists(png));
    std::filesystem::remove(job);
    std::filesystem::remove(png);
  }
}

}  // namespace
}  // namespace burin::output_cli_sim_test
