// What burin gcode / hpgl write goes through the simulator's interpreters (burin preview) without
// a single refused line, for every shipped profile and the pressure mode.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace burin::output_cli_sim_test {
namespace {

struct Outcome {
  int code = -1;
  std::string err;
};

Outcome burin(const std::string& args) {
  const std::string err = (std::filesystem::temp_directory_path() /
                           ("burin-output-sim-" + std::to_string(::getpid()) + ".err"))
                              .string();
  const std::string cmd = "cd '" BURIN_SOURCE_DIR "' && '" + std::string(BURIN_EXE) + "' " + args +
                          " >/dev/null 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::ostringstream s;
  s << in.rdbuf();
  std::filesystem::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, s.str()};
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
    Outcome r = burin(std::string(c.command) + " configs/scenes/default.json -q -o " + job +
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
