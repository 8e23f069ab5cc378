// The job journal and the resume point.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "burin/plotter/journal.hpp"

namespace bp = burin::plotter;

namespace {
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("burin-journal-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

// setup(-1) x2, then marks 0..2 of 3 lines each with a lift (-1) between, then a footer.
std::vector<burin::machine::OutputLine> job() {
  return {{"G21", -1},  {"G90", -1},  {"G0 X1", 0}, {"M3 S1", 0},    {"G1 X2", 0},  {"M5", -1},
          {"G0 X3", 1}, {"M3 S1", 1}, {"G1 X4", 1}, {"M5", -1},      {"T2 M0", -1}, {"G0 X5", 2},
          {"M3 S1", 2}, {"G1 X6", 2}, {"M5", -1},   {"G0 X0 Y0", -1}};
}
}  // namespace

TEST(Journal, RoundTripKeepsTheLastState) {
  const std::string path = temp_path("rt");
  const auto lines = job();
  {
    bp::JournalWriter w;
    std::string msg;
    ASSERT_TRUE(w.open(path, "scene.gcode", lines, 0, false, &msg)) << msg;
    w.record(5, 2);
    w.record(9, 6);
    w.close("disconnected", 9, 6);
  }
  bp::JournalState s;
  std::string msg;
  ASSERT_TRUE(bp::read_journal(path, &s, &msg)) << msg;
  EXPECT_EQ(s.job_name, "scene.gcode");
  EXPECT_EQ(s.lines, lines.size());
  EXPECT_EQ(s.hash, bp::job_hash(lines));
  EXPECT_EQ(s.acked, 9u);
  EXPECT_EQ(s.certain, 6u);
  EXPECT_EQ(s.outcome, "disconnected");
  EXPECT_FALSE(s.complete());
  // A second session appends; its records win.
  {
    bp::JournalWriter w;
    ASSERT_TRUE(w.open(path, "scene.gcode", lines, 5, true, &msg)) << msg;
    w.close("complete", lines.size(), lines.size());
  }
  ASSERT_TRUE(bp::read_journal(path, &s, &msg)) << msg;
  EXPECT_TRUE(s.complete());
  std::filesystem::remove(path);
}

TEST(Journal, CrashWithoutEndRecordKeepsTheLastAck) {
  const std::string path = temp_path("crash");
  {
    bp::JournalWriter w;
    std::string msg;
    ASSERT_TRUE(w.open(path, "j", job(), 0, false, &msg));
    w.record(8, 6);
  }  // destroyed without close(): like a killed process
  bp::JournalState s;
  std::string msg;
  ASSERT_TRUE(bp::read_journal(path, &s, &msg)) << msg;
  EXPECT_EQ(s.certain, 6u);
  EXPECT_TRUE(s.outcome.empty());
  std::filesystem::remove(path);
}

TEST(Journal, HashChangesWithTheJob) {
  auto a = job(), b = job();
  b[4].text = "G1 X2.5";
  EXPECT_NE(bp::job_hash(a), bp::job_hash(b));
  b = job();
  b[4].mark = 1;
  EXPECT_NE(bp::job_hash(a), bp::job_hash(b));
}

TEST(Journal, MalformedJournalNamesFileAndLine) {
  const std::string path = temp_path("bad");
  std::ofstream(path) << "burin-journal 1\njob j lines 3 hash 00ff\nack seven 2\n";
  bp::JournalState s;
  std::string msg;
  EXPECT_FALSE(bp::read_journal(path, &s, &msg));
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;
  std::ofstream(path) << "hello\n";
  EXPECT_FALSE(bp::read_journal(path, &s, &msg));
  EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
  std::filesystem::remove(path);
  EXPECT_FALSE(bp::read_journal(path, &s, &msg));
  EXPECT_NE(msg.find("no job journal"), std::string::npos) << msg;
}

TEST(Journal, ResumeStartsAfterTheLastCertainlyFinishedMark) {
  const auto lines = job();
  EXPECT_EQ(bp::resume_line(lines, 0), 0u);    // nothing certain: from the start
  EXPECT_EQ(bp::resume_line(lines, 3), 0u);    // mark 0 unfinished: setup again too
  EXPECT_EQ(bp::resume_line(lines, 5), 5u);    // mark 0 done (lines 2..4): its lift, then mark 1
  EXPECT_EQ(bp::resume_line(lines, 6), 5u);    // lift done, mark 1 not begun
  EXPECT_EQ(bp::resume_line(lines, 8), 5u);    // mark 1 half done: all of it again
  EXPECT_EQ(bp::resume_line(lines, 10), 9u);   // mark 1 done: the lift and the pen change again
  EXPECT_EQ(bp::resume_line(lines, 13), 9u);   // mark 2 unfinished
  EXPECT_EQ(bp::resume_line(lines, 14), 14u);  // all marks done: only the footer
  EXPECT_EQ(bp::resume_line(lines, 16), 16u);  // complete
  // Idempotent: resuming from a resume point gives the same point.
  for (std::size_t c = 0; c <= lines.size(); ++c)
    EXPECT_EQ(bp::resume_line(lines, bp::resume_line(lines, c)), bp::resume_line(lines, c));
}
