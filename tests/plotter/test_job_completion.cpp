// A job is complete only when the device confirmed it drew the end: a plotter that hangs up
// mid-job (the simulator's --drop-after: the bytes after line N vanish, then the link closes)
// must end with a failure, a journal that does not say complete, and a --resume that draws
// what was lost. Every streamer, every HP-GL flow mode, early / middle / late in the job.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "burin/plotter/journal.hpp"
#include "e2e_support.hpp"

namespace {

using namespace burin::test::e2e;
using burin::test::run_burin;

struct Case {
  const char* machine;  // kHpgl or kGrbl
  const char* flow;     // --flow, "" for the profile's
  long drop_after;
};

std::string name_of(const ::testing::TestParamInfo<Case>& info) {
  std::string n = std::string(info.param.machine == kHpgl ? "hpgl_" : "grbl_") +
                  (*info.param.flow ? info.param.flow : "profile") + "_drop" +
                  std::to_string(info.param.drop_after);
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << (c.machine == kHpgl ? "hp7475a" : "generic-grbl-servo") << " flow " << c.flow
      << " drop-after " << c.drop_after;
}

class JobCompletion : public ::testing::TestWithParam<Case> {};

// The device is set to the handshake the host uses, as a user sets a real plotter.
burin::MachineProfile device_for(const Case& c) {
  burin::MachineProfile m = burin::load_machine_profile(c.machine);
  const std::string f = c.flow;
  if (f == "xon-xoff") m.flow_control = burin::machine::Flow::xon_xoff;
  if (f == "esc-b" || f == "none") m.flow_control = burin::machine::Flow::none;
  return m;
}

std::vector<std::string> flow_args(const Case& c) {
  if (!*c.flow) return {};
  return {"--flow", c.flow};
}

}  // namespace

TEST_P(JobCompletion, AHangUpMidJobFailsKeepsTheJournalOpenAndResumeFinishesTheDrawing) {
  const Case c = GetParam();
  const burin::MachineProfile m = device_for(c);
  TempDir d("complete");
  auto ref = start_sim(m, d.file("ref.log"));
  std::vector<std::string> ref_args = flow_args(c);
  ref_args.insert(ref_args.end(), {"--journal", d.file("ref.journal")});
  const RunResult r0 = plot(*ref, c.machine, d, ref_args);
  ASSERT_EQ(r0.exit_code, 0) << r0.err;

  auto a = start_sim(m, d.file("a.log"), burin::sim::Faults{.drop_after = c.drop_after});
  const RunResult r1 = plot(*a, c.machine, d, flow_args(c));
  EXPECT_NE(r1.exit_code, 0) << "the plotter hung up after line " << c.drop_after
                             << " but burin said: " << r1.err;
  EXPECT_TRUE(contains(r1.err, "--resume")) << r1.err;
  burin::plotter::JournalState state;
  std::string message;
  ASSERT_TRUE(burin::plotter::read_journal(d.file("job.out.journal"), &state, &message)) << message;
  EXPECT_FALSE(state.complete());
  EXPECT_LE(state.certain, std::size_t(c.drop_after)) << "lines never received counted as drawn";

  auto b = start_sim(m, d.file("b.log"));
  std::vector<std::string> resume_args = flow_args(c);
  resume_args.push_back("--resume");
  const RunResult r2 = plot(*b, c.machine, d, resume_args);
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_FALSE(contains(r2.err, "nothing to resume")) << r2.err;
  auto both = pen_down(d.file("a.log"));
  const auto drawn_b = pen_down(d.file("b.log"));
  EXPECT_FALSE(drawn_b.empty()) << "resume drew nothing";
  both.insert(both.end(), drawn_b.begin(), drawn_b.end());
  EXPECT_GE(iou(m, both, pen_down(d.file("ref.log"))), 0.99);
}

INSTANTIATE_TEST_SUITE_P(
    EveryStreamerAndFlow, JobCompletion,
    ::testing::Values(Case{kHpgl.c_str(), "xon-xoff", 60}, Case{kHpgl.c_str(), "xon-xoff", 120},
                      Case{kHpgl.c_str(), "xon-xoff", 200}, Case{kHpgl.c_str(), "esc-b", 60},
                      Case{kHpgl.c_str(), "esc-b", 120}, Case{kHpgl.c_str(), "esc-b", 200},
                      Case{kHpgl.c_str(), "none", 60}, Case{kHpgl.c_str(), "none", 120},
                      Case{kHpgl.c_str(), "none", 200}, Case{kGrbl.c_str(), "", 60},
                      Case{kGrbl.c_str(), "", 120}, Case{kGrbl.c_str(), "", 200}),
    name_of);
