#include "burin/plotter/journal.hpp"

#include <chrono>
#include <cinttypes>
#include <cstring>
#include <fstream>
#include <sstream>

namespace burin::plotter {

namespace {
long long now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
constexpr long long kAckPeriodMs = 100;
}  // namespace

std::uint64_t job_hash(const std::vector<machine::OutputLine>& lines) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64
  const auto mix = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  for (const machine::OutputLine& l : lines) {
    mix(l.text.data(), l.text.size());
    mix(&l.mark, sizeof l.mark);
    mix("\n", 1);
  }
  return h;
}

JournalWriter::~JournalWriter() {
  if (file_) std::fclose(file_);
}

bool JournalWriter::open(const std::string& path, const std::string& job_name,
                         const std::vector<machine::OutputLine>& lines, std::size_t first_line,
                         bool append, std::string* message) {
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (!file_) {
    *message = path + ": cannot write the job journal: " + std::strerror(errno);
    return false;
  }
  if (!append) {
    std::fprintf(file_, "burin-journal 1\njob %s lines %zu hash %016" PRIx64 "\n", job_name.c_str(),
                 lines.size(), job_hash(lines));
    for (std::size_t i = 0; i < lines.size();) {
      std::size_t j = i;
      while (j < lines.size() && lines[j].mark == lines[i].mark) ++j;
      std::fprintf(file_, "m %zu %zu %d\n", i, j - i, lines[i].mark);
      i = j;
    }
  }
  std::fprintf(file_, "start %zu\n", first_line);
  std::fflush(file_);
  last_acked_ = last_certain_ = first_line;
  return true;
}

void JournalWriter::write_ack(std::size_t acked, std::size_t certain) {
  std::fprintf(file_, "ack %zu %zu\n", acked, certain);
  std::fflush(file_);  // survives a crash of burin (not a power cut: no fsync per line)
  last_acked_ = acked;
  last_certain_ = certain;
  last_write_ms_ = now_ms();
}

void JournalWriter::record(std::size_t acked, std::size_t certain) {
  if (!file_) return;
  if (certain != last_certain_ ||
      (acked != last_acked_ && now_ms() - last_write_ms_ >= kAckPeriodMs))
    write_ack(acked, certain);
}

void JournalWriter::close(const std::string& outcome, std::size_t acked, std::size_t certain) {
  if (!file_) return;
  std::fprintf(file_, "end %s %zu %zu\n", outcome.c_str(), acked, certain);
  std::fclose(file_);
  file_ = nullptr;
}

namespace {

// A line count: digits only. (istream >> size_t takes "-5" and wraps it to 2^64 - 5.)
struct Count {
  std::size_t* value;
};
std::istream& operator>>(std::istream& in, Count c) {
  std::string word;
  if (!(in >> word)) return in;
  if (word.empty() || word.size() > 18 || word.find_first_not_of("0123456789") != word.npos)
    in.setstate(std::ios::failbit);
  else
    *c.value = std::stoull(word);
  return in;
}

}  // namespace

bool read_journal(const std::string& path, JournalState* state, std::string* message) {
  std::ifstream in(path);
  if (!in) {
    *message = path + ": no job journal to resume from (" + std::strerror(errno) + ")";
    return false;
  }
  *state = JournalState{};
  std::string line;
  int number = 0;
  bool header = false, job = false;
  const auto bad = [&](const char* expected) {
    *message = path + ": line " + std::to_string(number) + ": expected " + expected;
    return false;
  };
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (number == 1) {
      int version = 0;
      if (key != "burin-journal" || !(words >> version) || version != 1)
        return bad("\"burin-journal 1\"");
      header = true;
    } else if (key == "job") {
      std::string lines_word, hash_word, hash_hex;
      if (!(words >> state->job_name >> lines_word >> Count{&state->lines} >> hash_word >>
            hash_hex) ||
          lines_word != "lines" || hash_word != "hash")
        return bad("\"job <name> lines <N> hash <hex>\"");
      state->hash = std::strtoull(hash_hex.c_str(), nullptr, 16);
      job = true;
    } else if (key == "ack") {
      if (!(words >> Count{&state->acked} >> Count{&state->certain}))
        return bad("\"ack <acked> <certain>\" (line counts, not negative)");
      state->outcome.clear();
    } else if (key == "end") {
      if (!(words >> state->outcome >> Count{&state->acked} >> Count{&state->certain}))
        return bad("\"end <outcome> <acked> <certain>\" (line counts, not negative)");
    } else if (key == "start") {
      std::size_t first = 0;
      if (!(words >> Count{&first})) return bad("\"start <line>\"");
      state->outcome.clear();
    } else if (key != "m" && !key.empty()) {
      return bad("a journal record (m, start, ack, end)");
    }
  }
  if (!header || !job) {
    *message = path + ": not a complete burin job journal (no header)";
    return false;
  }
  if (state->certain > state->acked || state->acked > state->lines) {
    *message = path + ": inconsistent counts (acked " + std::to_string(state->acked) +
               ", certain " + std::to_string(state->certain) + ", lines " +
               std::to_string(state->lines) + ")";
    return false;
  }
  return true;
}

std::size_t resume_line(const std::vector<machine::OutputLine>& lines, std::size_t certain) {
  // The first unfinished mark is the mark of the first marked line at or after `certain`
  // (marks are contiguous runs of lines); none left means only the footer is to be sent.
  if (certain >= lines.size()) return lines.size();  // complete: nothing to send
  std::size_t first = certain;
  while (first < lines.size() && lines[first].mark < 0) ++first;
  if (first < lines.size())
    while (first > 0 && lines[first - 1].mark == lines[first].mark) --first;
  // Back over the unmarked lines before it (pen changes, lifts, setup): they draw nothing, and
  // they put the device in the state the mark expects.
  while (first > 0 && lines[first - 1].mark < 0) --first;
  return first;
}

}  // namespace burin::plotter
