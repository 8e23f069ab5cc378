// Output files are written whole or not at all: a temporary file beside the target, then rename.
#pragma once
#include <functional>
#include <iosfwd>
#include <string>

namespace burin {

// Calls write(stream) on a temporary file next to `path`, then renames it over `path`.
// If write throws or the stream fails, the temporary is removed and the error propagates
// (std::runtime_error naming `path`); `path` is never left half-written.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace burin
