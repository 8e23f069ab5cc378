// HP 7475A: HP-GL interpreter, and the device's buffer, ESC . answers and XON/XOFF in simulated
// time.
#include <gtest/gtest.h>

#include "burin/sim/device.hpp"
#include "burin/sim/hpgl_interpreter.hpp"

namespace burin::sim {
namespace {

MachineProfile hpgl_machine() {
  MachineProfile m;
  m.name = "test-7475a";
  m.dialect = Dialect::hpgl;
  m.rx_buffer = 1024;
  m.flow_control = burin::machine::Flow::xon_xoff;
  m.pen_up_delay = m.pen_down_delay = 0.05;
  return m;
}

TEST(HpglInterpreter, PenStateMovesAndRelativeMode) {
  const MachineProfile m = hpgl_machine();
  HpglInterpreter h(m);
  std::vector<Block> b;
  EXPECT_EQ(h.execute_text("IN;SP1;PU100,200;PD300,200,300,400;PR10,0;PU;SP0;PD0,0;", 1, b), 0);
  std::vector<Block> moves;
  int touches = 0;
  for (const Block& x : b) {
    if (x.kind != Block::Kind::move) continue;
    if (x.from.x == x.to.x && x.from.y == x.to.y && x.pen_down)
      ++touches;  // the pen meeting the paper: a dot
    else
      moves.push_back(x);
  }
  EXPECT_EQ(touches, 1);
  ASSERT_EQ(moves.size(), 5u);
  EXPECT_FALSE(moves[0].pen_down);
  EXPECT_TRUE(moves[1].pen_down);
  EXPECT_TRUE(moves[2].pen_down);
  EXPECT_DOUBLE_EQ(moves[2].to.y, 400);
  EXPECT_TRUE(moves[3].pen_down);
  EXPECT_DOUBLE_EQ(moves[3].to.x, 310);  // PR: relative
  EXPECT_FALSE(moves[4].pen_down) << "SP0: no pen, nothing is drawn";
  EXPECT_EQ(moves[1].pen, 1);
}

TEST(HpglInterpreter, ErrorsAreKeptForOE) {
  const MachineProfile m = hpgl_machine();
  HpglInterpreter h(m);
  std::vector<Block> b;
  std::string answer;
  EXPECT_EQ(h.execute("ZZ1", 1, b), HpglError::unknown_instruction);
  EXPECT_EQ(h.execute("PA1,2,3", 1, b), HpglError::wrong_parameter_count);
  EXPECT_EQ(h.execute("SP9", 1, b), HpglError::bad_parameter);
  EXPECT_EQ(h.execute("PAx", 1, b), HpglError::bad_parameter);
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(h.execute("OE", 1, b, &answer), HpglError::none);
  EXPECT_EQ(answer, "3\r");
  answer.clear();
  h.execute("OE", 1, b, &answer);
  EXPECT_EQ(answer, "0\r") << "OE clears the error";
}

TEST(HpglInterpreter, SplitsInstructionsWithoutTerminators) {
  std::string instruction;
  std::size_t consumed = 0;
  ASSERT_TRUE(next_hpgl_instruction("PA10,20PD;", false, instruction, consumed));
  EXPECT_EQ(instruction, "PA10,20");
  EXPECT_EQ(consumed, 7u);
  EXPECT_FALSE(next_hpgl_instruction("PA10,2", false, instruction, consumed)) << "may go on";
  EXPECT_TRUE(next_hpgl_instruction("PA10,2", true, instruction, consumed));
}

struct Rig {
  explicit Rig(Faults f = {}, double speed = 1.0) : device(make_device(hpgl_machine(), f, speed)) {
    device->advance(0);
  }
  std::string send(const std::string& text, double t) {
    device->receive(text, t);
    device->advance(t);
    return device->take_output(t);
  }
  std::unique_ptr<Device> device;
};

TEST(HpglDevice, EscBAnswersTheTrueFreeSpace) {
  Rig rig({}, 1.0);
  EXPECT_EQ(rig.send("\x1b.B", 0), "1024\r");
  // The first instruction starts moving (leaves the buffer); the rest wait in the buffer.
  const std::string job = "IN;SP1;PD8000,7000;PU0,0;PD8000,0;";
  rig.send(job, 0.01);
  const int buffered = 1024 - rig.device->rx_free();
  EXPECT_GT(buffered, 0);
  EXPECT_EQ(rig.send("\x1b.B", 0.02), std::to_string(1024 - buffered) + "\r");
  EXPECT_EQ(rig.send("\x1b.O", 0.02), "0\r") << "busy";
  rig.send("", 20);
  EXPECT_EQ(rig.send("\x1b.B", 20), "1024\r");
  EXPECT_EQ(rig.send("\x1b.O", 20), "8\r") << "buffer empty and idle";
}

TEST(HpglDevice, EscEReportsUnknownInstructionsAndOverflow) {
  Rig rig({}, 0);
  rig.send("IN;QQ;", 0);
  EXPECT_EQ(rig.send("\x1b.E", 0), "1\r");
  EXPECT_EQ(rig.send("\x1b.E", 0), "0\r") << "reading clears it";
  rig.send("\x1b.X", 0);
  EXPECT_EQ(rig.send("\x1b.E", 0), "11\r") << "invalid byte after ESC .";
}

TEST(HpglDevice, XoffWhenNearlyFullXonWhenDrained) {
  Rig rig({}, 1.0);
  std::string job = "IN;SP1;";
  for (int i = 0; i < 100; ++i)
    job += "PD" + std::to_string(i * 50) + "," + std::to_string((i % 2) * 4000) + ";";
  ASSERT_GT(job.size(), 1000u);
  const std::string out = rig.send(job.substr(0, 1000), 0.001);
  EXPECT_NE(out.find('\x13'), std::string::npos) << "XOFF once fewer than 128 bytes are free";
  EXPECT_EQ(rig.device->stats().xoff_sent, 1);
  EXPECT_EQ(rig.device->stats().bytes_lost, 0);
  std::string later;
  for (double t = 0.1; t < 60 && later.find('\x11') == std::string::npos; t += 0.1)
    later += rig.send("", t);
  EXPECT_NE(later.find('\x11'), std::string::npos) << "XON once half the buffer is free again";
  EXPECT_GE(rig.device->rx_free(), 512);
}

TEST(HpglDevice, BytesBeyondTheBufferAreLost) {
  Rig rig({}, 1.0);
  std::string job = "IN;SP1;PD10000,7000;";
  while (job.size() < 1500) job += "PA1,1;";
  rig.send(job, 0.001);
  EXPECT_GT(rig.device->stats().bytes_lost, 0);
  EXPECT_EQ(rig.send("\x1b.E", 0.002), "16\r");
}

}  // namespace
}  // namespace burin::sim
