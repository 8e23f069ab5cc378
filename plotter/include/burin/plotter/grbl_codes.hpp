// GRBL 1.1 error and alarm numbers with their meanings (from GRBL's doc/csv tables), so a
// streamer can say what error:N means. Stable numbers: they are GRBL's own.
#pragma once
#include <cstddef>

namespace burin::grbl {

const char* error_description(int code);  // "unknown error" if not in GRBL's table
const char* alarm_description(int code);  // "unknown alarm" if not in GRBL's table

}  // namespace burin::grbl
