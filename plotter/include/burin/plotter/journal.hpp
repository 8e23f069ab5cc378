// The job journal: a small append-only text file next to the job (docs/streaming.md) that says
// which lines the device acknowledged, which it certainly executed, and which mark each line
// belongs to, so `burin plot --resume` can restart at the first mark not certainly finished.
//
//   burin-journal 1
//   job <name> lines <N> hash <16 hex digits>   FNV-1a over every line's text and mark id
//   m <first> <count> <mark>                     runs of lines with one mark id (-1: setup/travel)
//   start <first line sent in this session>
//   ack <acked> <certain>                        absolute indices, one past the last line
//   end <outcome> <acked> <certain>              outcome: a stream_status_description() key
//
// Line indices are 0-based positions in the job. The last ack/end record is the state.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "burin/plotter/stream.hpp"

namespace burin::plotter {

std::uint64_t job_hash(const std::vector<machine::OutputLine>& lines);

class JournalWriter {
 public:
  JournalWriter() = default;
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  // A fresh journal (header, mark table, "start first_line"); or, with append, one more
  // session on an existing journal ("start first_line" only). false + *message on failure.
  bool open(const std::string& path, const std::string& job_name,
            const std::vector<machine::OutputLine>& lines, std::size_t first_line, bool append,
            std::string* message);
  // Appends "ack" when the certain count grew, or at most every 100 ms for acks alone.
  void record(std::size_t acked, std::size_t certain);
  // Appends "end outcome acked certain" and closes. outcome: "complete" or a status word.
  void close(const std::string& outcome, std::size_t acked, std::size_t certain);
  bool is_open() const { return file_ != nullptr; }

 private:
  void write_ack(std::size_t acked, std::size_t certain);
  std::FILE* file_ = nullptr;
  std::size_t last_acked_ = 0, last_certain_ = 0;
  long long last_write_ms_ = 0;
};

struct JournalState {
  std::string job_name;
  std::uint64_t hash = 0;
  std::size_t lines = 0;
  std::size_t acked = 0, certain = 0;
  std::string outcome;  // empty if the session died without an "end" record
  bool complete() const { return outcome == "complete"; }
};

// Reads a journal. false + *message (naming the file and line) when missing or malformed.
bool read_journal(const std::string& path, JournalState* state, std::string* message);

// The first line to send on resume: one past the last line of the last mark that ended before
// `certain` (so the travel into the next mark, pen changes and lifts are sent again, and no
// finished mark is drawn twice). 0 if no mark finished.
std::size_t resume_line(const std::vector<machine::OutputLine>& lines, std::size_t certain);

}  // namespace burin::plotter
