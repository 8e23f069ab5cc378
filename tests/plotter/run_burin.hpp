// Runs the burin executable as a child process with a time limit (tests never hang).
#pragma once
#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace burin::test {

struct RunResult {
  int exit_code = -1;  // -1 if killed by a signal or the time limit
  bool timed_out = false;
  std::string out, err;
};

// `during` is called with the child's pid right after it started (e.g. to send a signal).
RunResult run_burin(const std::vector<std::string>& args, int timeout_seconds,
                    const std::function<void(pid_t)>& during = {});

// A fresh empty directory under the temp dir, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace burin::test
