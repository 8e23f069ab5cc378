#include "burin/base/number_format.hpp"

#include <algorithm>
#include <charconv>

#include "burin/base/number_chars.hpp"

namespace burin {

void append_fixed(std::string& out, double value, int decimals) {
  // 309 integer digits at most for a finite double, plus sign, point and decimals.
  char buf[330];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed,
                                       std::clamp(decimals, 0, 17));
  out.append(buf, trim_fixed(buf, ec == std::errc{} ? end : buf));
}

std::string format_fixed(double value, int decimals) {
  std::string s;
  append_fixed(s, value, decimals);
  return s;
}

std::string format_short(double value) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 6);
  return std::string(buf, ec == std::errc{} ? end : buf);
}

}  // namespace burin
