// burin pack and burin unpack as a user runs them. The reply the tests feed unpack is built
// from frames this test encodes by hand from docs/firmware.md, not by the firmware's code.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "burin/core/job.hpp"
#include "cli_support.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace burin {
namespace {

namespace fs = std::filesystem;
using test::run_burin;

class McuCli : public test::TempDirTest {
 protected:
  McuCli() : TempDirTest("burin-mcu-cli-") {}
};

const std::string kScene = BURIN_SOURCE_DIR "/configs/scenes/fig02-mask.json";

void put32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(std::uint8_t(v >> (8 * i)));
}

void frame(std::vector<std::uint8_t>& b, char type, const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> body{std::uint8_t(type)};
  put32(body, std::uint32_t(payload.size()));
  body.insert(body.end(), payload.begin(), payload.end());
  b.push_back(0xa5);
  b.insert(b.end(), body.begin(), body.end());
  put32(b, crc32_update(0, body.data(), body.size()));
}

std::vector<std::uint8_t> end_payload(std::uint8_t status) {
  std::vector<std::uint8_t> p{status, 0, 0, 0};
  for (std::uint32_t v : {104u, 1000u, 5000u, 300u, 250u, 25000000u}) put32(p, v);
  return p;
}

void write(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

TEST_F(McuCli, HelpHasExamples) {
  for (const char* cmd : {"pack --help", "unpack --help"}) {
    const auto r = run_burin(cmd);
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("Examples:"), std::string::npos) << cmd;
  }
}

TEST_F(McuCli, PackWritesAJobTheReaderAccepts) {
  ASSERT_EQ(run_burin("pack '" + kScene + "' -o '" + out("job.bin") + "'").code, 0);
  const std::string bytes = test::read_file(out("job.bin"));
  std::vector<double> aligned(bytes.size() / 8 + 1);
  std::memcpy(aligned.data(), bytes.data(), bytes.size());
  JobHeader h;
  EXPECT_EQ(check_job(reinterpret_cast<const std::uint8_t*>(aligned.data()), bytes.size(), h),
            JobStatus::ok);
  EXPECT_EQ(h.shape_count, 1u);
}

TEST_F(McuCli, PackOfABadSceneNamesItAndWritesNothing) {
  write(out("bad.json"), {'{', '}'});
  const auto r = run_burin("pack '" + out("bad.json") + "' -o '" + out("job.bin") + "'");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out("job.bin")));
}

TEST_F(McuCli, UnpackTurnsFramesIntoMarksAndFigures) {
  ASSERT_EQ(run_burin("pack '" + kScene + "' -o '" + out("job.bin") + "'").code, 0);
  std::vector<std::uint8_t> reply;
  frame(reply, 'J', std::vector<std::uint8_t>(20, 0));
  std::vector<std::uint8_t> mark{0, 0, 1, 0};
  put32(mark, 2);
  for (float v : {1.5f, 2.0f, 0.25f, 3.5f, 4.0f, 0.5f}) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    put32(mark, u);
  }
  frame(reply, 'M', mark);
  frame(reply, 'E', end_payload(0));
  write(out("reply.bin"), reply);
  const auto r = run_burin("unpack '" + out("reply.bin") + "' --job '" + out("job.bin") + "' -o '" +
                           out("m.json") + "' --icount-shift 0");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ram: 6404 bytes"), std::string::npos) << r.out;       // 104+1000+5000+300
  EXPECT_NE(r.out.find("instructions: 10000 "), std::string::npos) << r.out;  // 250 x 40 ns
  const std::string marks = test::read_file(out("m.json"));
  EXPECT_NE(marks.find("\"blob\""), std::string::npos) << marks;
  EXPECT_NE(marks.find("3.5"), std::string::npos) << marks;
}

TEST_F(McuCli, UnpackRefusesADamagedFrameNamingTheByte) {
  ASSERT_EQ(run_burin("pack '" + kScene + "' -o '" + out("job.bin") + "'").code, 0);
  std::vector<std::uint8_t> reply;
  frame(reply, 'J', std::vector<std::uint8_t>(20, 0));
  frame(reply, 'E', end_payload(0));
  reply[40] ^= 1;  // inside the end frame (from byte 30: the 'J' frame is 30 bytes)
  write(out("reply.bin"), reply);
  const auto r = run_burin("unpack '" + out("reply.bin") + "' --job '" + out("job.bin") + "' -o '" +
                           out("m.json") + "'");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("byte 30"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("CRC-32"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out("m.json")));
}

}  // namespace
}  // namespace burin
