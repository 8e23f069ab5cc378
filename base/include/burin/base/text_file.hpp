// Input files read whole (scenes, SVG drawings, machine profiles, jobs to preview).
#pragma once
#include <string>

namespace burin {

// The whole file as text, at most 512 MiB; InputError naming the file (and the system's reason)
// when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace burin
