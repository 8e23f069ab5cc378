#include "burin/base/number_format.hpp"

#include <algorithm>
#include <charconv>

namespace burin {

void append_fixed(std::string& out, double value, int decimals) {
  // 309 integer digits at most for a finite double, plus sign, point and decimals.
  char buf[330];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed,
                                       std::clamp(decimals, 0, 17));
  char* last = ec == std::errc{} ? end : buf;
  if (std::find(buf, last, '.') != last) {
    while (last[-1] == '0') --last;
    if (last[-1] == '.') --last;
  }
  if (last - buf == 2 && buf[0] == '-' && buf[1] == '0') {
    out += '0';
    return;
  }
  out.append(buf, last);
}

std::string format_fixed(double value, int decimals) {
  std::string s;
  append_fixed(s, value, decimals);
  return s;
}

}  // namespace burin
